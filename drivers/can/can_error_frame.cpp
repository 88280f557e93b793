#include "drivers/can/can_error_frame.hpp"

namespace dvlc::drivers {

CanErrorReport parse_can_error_frame(const hal::CanFrame& f) {
  using namespace can_err;
  CanErrorReport r;
  auto add = [&](const char* t) {
    if (!r.text.empty()) r.text += ", ";
    r.text += t;
  };
  const uint32_t cls = f.id;
  if (f.len >= 8) {
    r.tx_error_counter = f.data[6];
    r.rx_error_counter = f.data[7];
  }
  if (cls & kTxTimeout) add("tx timeout");
  if (cls & kLostArbitration) add("lost arbitration");
  if (cls & kController) {
    const uint8_t c = f.len >= 2 ? f.data[1] : 0;
    if (c & (kCrtlRxOverflow | kCrtlTxOverflow)) {
      r.overflow = true;
      add("controller: buffer overflow");
    }
    if (c & (kCrtlRxPassive | kCrtlTxPassive)) {
      r.state = hal::CanBusState::ErrorPassive;
      add(c & kCrtlTxPassive ? "controller: tx-passive" : "controller: rx-passive");
    } else if (c & (kCrtlRxWarning | kCrtlTxWarning)) {
      r.state = hal::CanBusState::ErrorWarning;
      add(c & kCrtlTxWarning ? "controller: tx-warning" : "controller: rx-warning");
    } else if (c & kCrtlActive) {
      r.state = hal::CanBusState::ErrorActive;
      add("controller: error-active again");
    }
  }
  if (cls & kProtocol) {
    r.protocol = true;
    add("protocol violation");
  }
  if (cls & kTransceiver) add("transceiver");
  if (cls & kNoAck) {
    r.no_ack = true;
    add("no ack");
  }
  if (cls & kBusError) add("bus error");
  if (cls & kBusOff) {
    r.bus_off = true;
    r.state = hal::CanBusState::BusOff;
    add("bus-off");
  }
  if (cls & kRestarted) {
    r.restarted = true;
    r.state = hal::CanBusState::ErrorActive;
    add("controller restarted");
  }
  if (r.text.empty()) r.text = "unspecified error";
  return r;
}

}  // namespace dvlc::drivers
