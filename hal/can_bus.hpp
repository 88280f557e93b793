#pragma once
// The CAN bus interface every backend implements (SocketCAN, UDP multicast in
// cannelloni format, in-process memory bus). Every frame a member sends is
// received by every other member of the same bus, never by the sender itself,
// as on a real bus with CAN_RAW's default of no own-message reception.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hal/can_frame.hpp"
#include "hal/clock.hpp"

namespace dvlc::hal {

enum class IoResult { Ok, WouldBlock, Timeout, Error };

inline const char* to_string(IoResult r) {
  switch (r) {
    case IoResult::Ok: return "ok";
    case IoResult::WouldBlock: return "would-block";
    case IoResult::Timeout: return "timeout";
    case IoResult::Error: return "error";
  }
  return "?";
}

// Fault confinement state of the controller (ISO 11898-1).
enum class CanBusState { ErrorActive, ErrorWarning, ErrorPassive, BusOff };

inline const char* to_string(CanBusState s) {
  switch (s) {
    case CanBusState::ErrorActive: return "error-active";
    case CanBusState::ErrorWarning: return "error-warning";
    case CanBusState::ErrorPassive: return "error-passive";
    case CanBusState::BusOff: return "bus-off";
  }
  return "?";
}

// Accept a frame when (frame.id & mask) == (id & mask) and the id width matches.
struct CanFilter {
  uint32_t id = 0;
  uint32_t mask = 0;
  bool extended = false;
  bool matches(const CanFrame& f) const { return f.extended == extended && (f.id & mask) == (id & mask); }
};

struct CanBusStats {
  uint64_t tx = 0;             // frames sent
  uint64_t rx = 0;             // frames delivered to the caller
  uint64_t errors = 0;         // send/receive errors and error frames
  uint64_t dropped = 0;        // frames lost (queue overflow, injected loss, decode failure)
  uint64_t would_block = 0;    // sends refused for back-pressure
  uint64_t bus_off_count = 0;  // transitions into bus-off
  uint8_t tx_error_counter = 0;
  uint8_t rx_error_counter = 0;
};

class CanBus {
 public:
  virtual ~CanBus() = default;
  // Queue one frame for transmission, waiting at most `deadline` for room.
  // Ok, WouldBlock (no room before the deadline), Error (bus-off, bad frame).
  virtual IoResult send(const CanFrame& frame, Duration deadline) = 0;
  // The next frame that passes the filters. A zero timeout never waits and
  // returns WouldBlock when nothing is pending; otherwise Timeout.
  virtual IoResult receive(CanFrame& frame, Duration timeout) = 0;
  // Replace the acceptance filters; an empty list accepts every frame.
  virtual bool set_filters(std::span<const CanFilter> filters) = 0;
  virtual CanBusState state() const = 0;
  virtual CanBusStats stats() const = 0;
  // One line for a person: backend, name, state, counters, last error.
  virtual std::string status() const = 0;
  // The URI it was opened with ("memory:base", "udp:239.0.0.1:20000", ...).
  virtual std::string uri() const = 0;
};

inline bool passes(std::span<const CanFilter> filters, const CanFrame& f) {
  if (filters.empty()) return true;
  for (const auto& flt : filters)
    if (flt.matches(f)) return true;
  return false;
}

}  // namespace dvlc::hal
