#pragma once
// hal::Clock on CLOCK_REALTIME (the Unix epoch): the clock robots share when
// they keep their system clocks synchronised (NTP, PTP). dvlcd stamps and
// checks authenticated team messages with it on hardware (hal: hardware);
// messages older than the link's max_age, or further ahead than it, are
// rejected, so the robots' clocks must agree to well within max_age (30 s by
// default; NTP keeps them within milliseconds). Not monotonic: a clock step
// shows up as stale messages for a moment, not as a fault.
#include <time.h>

#include <cstdint>

#include "hal/clock.hpp"

namespace dvlc::drivers {

class RealtimeClock final : public hal::Clock {
 public:
  hal::Time now() const override {
    timespec ts;
    ::clock_gettime(CLOCK_REALTIME, &ts);
    return hal::Time(int64_t(ts.tv_sec) * 1000000000 + ts.tv_nsec);
  }
};

}  // namespace dvlc::drivers
