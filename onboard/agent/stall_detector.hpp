#pragma once
// A body commanded to move that does not: something the map does not show
// is touching it (a wall end the coarse grid rounds away, a thin leg, glass).
// Fed with every control step's pose and the velocity commanded before it;
// reports the contact point, on the side the body was pushing towards, once
// per stall. Pure: time comes from the caller.
#include <deque>
#include <optional>

#include "hal/types.hpp"

namespace dvlc::onboard {

struct StallConfig {
  double min_speed = 0.1;     // m/s commanded: below it nothing is expected to move
  double window_s = 0.5;      // commanded that long ...
  double max_progress = 0.03; // ... and moved less than this (m): stalled
  double cooldown_s = 1.0;    // after a report, the next one at the earliest
};

class StallDetector {
 public:
  explicit StallDetector(double body_radius, StallConfig cfg = {}) : radius_(body_radius), cfg_(cfg) {}
  // `commanded` is the world-frame velocity commanded since the previous
  // call. Returns the contact point when the body stalled.
  std::optional<hal::Vec2> feed(double t_s, hal::Vec2 position, hal::Vec2 commanded);
  void reset() { samples_.clear(); }

 private:
  struct Sample {
    double t;
    hal::Vec2 p, v;
  };
  double radius_;
  StallConfig cfg_;
  std::deque<Sample> samples_;
  double last_report_ = -1e9;
};

}  // namespace dvlc::onboard
