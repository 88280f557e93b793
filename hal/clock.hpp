#pragma once
// The time source every module of onboard/ and drivers/ is given. Nothing in
// those folders reads std::chrono::steady_clock directly: in simulation the
// world's clock is injected, on a robot a steady clock.
#include <chrono>
#include <cstdint>

namespace dvlc::hal {

using Duration = std::chrono::nanoseconds;
// Time since the clock's epoch (sim start, or the daemon's start).
using Time = std::chrono::nanoseconds;

inline double to_seconds(Duration d) { return std::chrono::duration<double>(d).count(); }
inline Duration from_seconds(double s) {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

class Clock {
 public:
  virtual ~Clock() = default;
  virtual Time now() const = 0;
};

}  // namespace dvlc::hal
