#pragma once
// One CAN (or CAN FD) frame as every bus backend and the CANopen layer see it.
// The identifier is kept without flag bits; the Linux wire encoding of
// linux/can.h (EFF/RTR/ERR flags in the top three bits) is produced by
// wire_id() and read back by from_wire_id().
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <span>
#include <string>

#include "hal/clock.hpp"

namespace dvlc::hal {

constexpr uint32_t kCanSffMask = 0x000007FFu;  // 11-bit identifier
constexpr uint32_t kCanEffMask = 0x1FFFFFFFu;  // 29-bit identifier
constexpr uint32_t kCanEffFlag = 0x80000000u;  // linux/can.h CAN_EFF_FLAG
constexpr uint32_t kCanRtrFlag = 0x40000000u;  // CAN_RTR_FLAG
constexpr uint32_t kCanErrFlag = 0x20000000u;  // CAN_ERR_FLAG
constexpr std::size_t kCanMaxData = 8;
constexpr std::size_t kCanFdMaxData = 64;

struct CanFrame {
  uint32_t id = 0;         // 11-bit, or 29-bit when extended
  bool extended = false;   // 29-bit identifier
  bool rtr = false;        // remote transmission request (len = requested length)
  bool error = false;      // error frame (id carries the error class bits)
  bool fd = false;         // CAN FD frame (up to 64 data bytes)
  bool brs = false;        // FD bit-rate switch
  uint8_t len = 0;         // data length in bytes
  std::array<uint8_t, kCanFdMaxData> data{};
  Time timestamp{0};       // reception time on the bus's clock

  static CanFrame make(uint32_t id, std::initializer_list<uint8_t> bytes, bool extended = false) {
    CanFrame f;
    f.id = id & (extended ? kCanEffMask : kCanSffMask);
    f.extended = extended;
    f.len = static_cast<uint8_t>(std::min(bytes.size(), kCanMaxData));
    std::copy_n(bytes.begin(), f.len, f.data.begin());
    return f;
  }
  static CanFrame make(uint32_t id, std::span<const uint8_t> bytes, bool extended = false) {
    CanFrame f;
    f.id = id & (extended ? kCanEffMask : kCanSffMask);
    f.extended = extended;
    f.len = static_cast<uint8_t>(std::min(bytes.size(), kCanMaxData));
    std::copy_n(bytes.begin(), f.len, f.data.begin());
    return f;
  }

  std::span<const uint8_t> payload() const { return {data.data(), rtr ? 0u : len}; }
  std::size_t max_len() const { return fd ? kCanFdMaxData : kCanMaxData; }
  bool valid() const {
    if (len > max_len()) return false;
    if (fd && rtr) return false;  // FD has no remote frames
    return id <= (extended ? kCanEffMask : kCanSffMask);
  }

  // The 32-bit can_id of linux/can.h (and of the cannelloni wire format).
  uint32_t wire_id() const {
    uint32_t w = id & (extended ? kCanEffMask : kCanSffMask);
    if (extended) w |= kCanEffFlag;
    if (rtr) w |= kCanRtrFlag;
    if (error) w |= kCanErrFlag;
    return w;
  }
  void set_wire_id(uint32_t w) {
    extended = (w & kCanEffFlag) != 0;
    rtr = (w & kCanRtrFlag) != 0;
    error = (w & kCanErrFlag) != 0;
    id = w & (extended ? kCanEffMask : kCanSffMask);
  }

  // Equality ignores the timestamp and bytes past len.
  bool operator==(const CanFrame& o) const {
    return id == o.id && extended == o.extended && rtr == o.rtr && error == o.error && fd == o.fd &&
           brs == o.brs && len == o.len && std::equal(data.begin(), data.begin() + (rtr ? 0 : len), o.data.begin());
  }
};

// candump style: "123#1122", "12345678#", "123#R", "123##1AABB" (FD).
inline std::string to_string(const CanFrame& f) {
  char buf[16];
  std::snprintf(buf, sizeof buf, f.extended ? "%08X" : "%03X", static_cast<unsigned>(f.id));
  std::string s = buf;
  s += '#';
  if (f.error) s = "ERR:" + s;
  if (f.rtr) return s + "R";
  if (f.fd) s += f.brs ? "#1" : "#0";
  for (std::size_t i = 0; i < f.len && i < f.data.size(); ++i) {
    std::snprintf(buf, sizeof buf, "%02X", f.data[i]);
    s += buf;
  }
  return s;
}

}  // namespace dvlc::hal
