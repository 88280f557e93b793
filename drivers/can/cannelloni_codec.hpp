#pragma once
// The UDP packet format of cannelloni, version 2 (pure functions):
//   header: version (=2), op_code (DATA=0), seq_no, count (u16 big-endian)
//   per frame: can_id (u32 big-endian, EFF/RTR/ERR flags as linux/can.h),
//              len (| 0x80 for CAN FD), [flags byte when FD], data (none for RTR)
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hal/can_frame.hpp"

namespace dvlc::drivers {

constexpr uint8_t kCannelloniVersion = 2;
constexpr uint8_t kCannelloniOpData = 0;
constexpr uint8_t kCannelloniFdFlag = 0x80;
constexpr uint8_t kCanFdBrsFlag = 0x01;  // linux/can.h CANFD_BRS
constexpr std::size_t kCannelloniHeaderSize = 5;
constexpr std::size_t kCannelloniMaxPacket = 1472;  // one Ethernet-MTU UDP payload

// Bytes one frame takes in a packet.
std::size_t cannelloni_frame_size(const hal::CanFrame& f);

// Encodes as many frames as fit into `out`; returns the bytes written
// (0 when not even the header fits) and sets `encoded` to the frame count.
std::size_t encode_cannelloni(std::span<const hal::CanFrame> frames, uint8_t seq_no, std::span<uint8_t> out,
                              std::size_t& encoded);
std::vector<uint8_t> encode_cannelloni(std::span<const hal::CanFrame> frames, uint8_t seq_no);

struct CannelloniPacket {
  bool ok = false;
  std::string error;  // why the packet was rejected (partial frames are kept)
  uint8_t seq_no = 0;
  std::vector<hal::CanFrame> frames;
};

CannelloniPacket decode_cannelloni(std::span<const uint8_t> packet);

}  // namespace dvlc::drivers
