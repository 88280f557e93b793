#pragma once
// hal::Clock on CLOCK_MONOTONIC, for the processes that run against real
// time (dvlcd on a robot, the multi-process CAN tests and benchmarks). Its
// epoch is its construction; monotonic_ns() is system-wide and comparable
// between processes on one host.
#include <time.h>

#include <cstdint>

#include "hal/clock.hpp"

namespace dvlc::drivers {

inline int64_t monotonic_ns() {
  timespec ts;
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return int64_t(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

class SteadyClock final : public hal::Clock {
 public:
  SteadyClock() : epoch_ns_(monotonic_ns()) {}
  hal::Time now() const override { return hal::Time(monotonic_ns() - epoch_ns_); }

 private:
  int64_t epoch_ns_;
};

}  // namespace dvlc::drivers
