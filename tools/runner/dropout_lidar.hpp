#pragma once
// A LiDAR that goes silent (issue 9, fault matrix): every sweep of the inner
// hal::Lidar in [from, to) of the injected clock is swallowed, as a LiDAR
// whose network cable is pulled would; outside it, sweeps pass through.
#include <cstdint>

#include "hal/clock.hpp"
#include "hal/sensors.hpp"

namespace dvlc::tools {

class DropoutLidar final : public hal::Lidar {
 public:
  DropoutLidar(hal::Lidar& inner, const hal::Clock& clock, double from_s, double to_s)
      : inner_(inner), clock_(clock), from_s_(from_s), to_s_(to_s) {}

  std::optional<hal::LidarScan> poll() override {
    auto scan = inner_.poll();
    const double t = hal::to_seconds(clock_.now());
    if (scan && t >= from_s_ && t < to_s_) {
      ++dropped_;
      return std::nullopt;
    }
    return scan;
  }
  double max_range() const override { return inner_.max_range(); }
  double mount_height() const override { return inner_.mount_height(); }
  uint64_t dropped() const { return dropped_; }

 private:
  hal::Lidar& inner_;
  const hal::Clock& clock_;
  double from_s_, to_s_;
  uint64_t dropped_ = 0;
};

}  // namespace dvlc::tools
