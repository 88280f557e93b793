#pragma once
// The external odometry datagram: one pose from a LiDAR-inertial odometry
// process (FAST-LIO, KISS-ICP, a motion-capture bridge) to dvlcd over UDP.
// 52 bytes, little-endian, no padding:
//
//   offset size  field
//        0    4  magic   "DVOD" (0x44 0x56 0x4F 0x44)
//        4    2  version 1
//        6    2  flags   0 (reserved)
//        8    4  seq     uint32, +1 per datagram (wraps)
//       12    8  time_ns int64, the sender's clock (informational: the
//                        receiver stamps with its own clock)
//       20    8  x       float64, metres, world frame
//       28    8  y       float64
//       36    8  z       float64 (height above the floor)
//       44    8  yaw     float64, radians counter-clockwise from +x
//
// A sender in Python: struct.pack('<4sHHIqdddd', b'DVOD', 1, 0, seq, t_ns, x, y, z, yaw).
#include <array>
#include <cstdint>
#include <span>

#include "hal/types.hpp"

namespace dvlc::drivers::odometry {

constexpr size_t kDatagramSize = 52;
constexpr std::array<uint8_t, 4> kMagic{'D', 'V', 'O', 'D'};
constexpr uint16_t kVersion = 1;
constexpr uint16_t kDefaultPort = 9870;

struct Datagram {
  uint32_t seq = 0;
  int64_t time_ns = 0;
  hal::Pose pose;
};

enum class DecodeResult { Ok, WrongSize, BadMagic, BadVersion, NotFinite };
const char* decode_result_name(DecodeResult r);

std::array<uint8_t, kDatagramSize> encode(const Datagram& d);
DecodeResult decode(std::span<const uint8_t> bytes, Datagram& out);

// seq a is newer than b, with wrap-around (serial number arithmetic).
inline bool seq_newer(uint32_t a, uint32_t b) { return static_cast<int32_t>(a - b) > 0; }

}  // namespace dvlc::drivers::odometry
