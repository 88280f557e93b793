#pragma once
// Pure parser of Linux SocketCAN error frames (linux/can/error.h layout):
// the error class in the id bits, the controller status in data[1], the
// transmit and receive error counters in data[6] and data[7].
#include <cstdint>
#include <optional>
#include <string>

#include "hal/can_bus.hpp"

namespace dvlc::drivers {

namespace can_err {
constexpr uint32_t kTxTimeout = 0x001;
constexpr uint32_t kLostArbitration = 0x002;
constexpr uint32_t kController = 0x004;
constexpr uint32_t kProtocol = 0x008;
constexpr uint32_t kTransceiver = 0x010;
constexpr uint32_t kNoAck = 0x020;
constexpr uint32_t kBusOff = 0x040;
constexpr uint32_t kBusError = 0x080;
constexpr uint32_t kRestarted = 0x100;
constexpr uint32_t kCounters = 0x200;
// data[1] when kController is set
constexpr uint8_t kCrtlRxOverflow = 0x01;
constexpr uint8_t kCrtlTxOverflow = 0x02;
constexpr uint8_t kCrtlRxWarning = 0x04;
constexpr uint8_t kCrtlTxWarning = 0x08;
constexpr uint8_t kCrtlRxPassive = 0x10;
constexpr uint8_t kCrtlTxPassive = 0x20;
constexpr uint8_t kCrtlActive = 0x40;
}  // namespace can_err

struct CanErrorReport {
  std::optional<hal::CanBusState> state;  // new controller state, if the frame says
  bool bus_off = false;
  bool restarted = false;
  bool overflow = false;
  bool no_ack = false;
  bool protocol = false;
  uint8_t tx_error_counter = 0;
  uint8_t rx_error_counter = 0;
  std::string text;  // "bus-off", "controller: tx-passive", ...
};

CanErrorReport parse_can_error_frame(const hal::CanFrame& f);

}  // namespace dvlc::drivers
