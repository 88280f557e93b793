#pragma once
// Freshness of the LiDAR (issue 9, LiDAR dropout): which sweeps may enter the
// map and how fast the body may move on what it has seen.
//   accept()        a sweep is fused only when it is newer than the last one
//                   accepted, not older than max_age_s on the agent's clock,
//                   and has points (an empty or repeated sweep is not "free
//                   space", and a late one would be placed with the wrong pose).
//   speed_factor()  1 while the last accepted sweep is at most slow_after_s
//                   old, falling linearly to 0 at stop_after_s, then 0: the
//                   obstacle checks need fresh data, so without it the robot
//                   slows and then holds where it is; it resumes at the next
//                   fresh sweep.
// A body without a LiDAR is never held (it has nothing to wait for).
#include <cstdint>
#include <string>

#include "hal/types.hpp"

namespace dvlc::onboard {

struct ScanWatchdogConfig {
  double max_age_s = 1.0;     // older sweeps are not fused
  double slow_after_s = 0.6;  // full speed up to this age of the last fresh sweep
  double stop_after_s = 1.2;  // held from this age on
};

struct ScanWatchdogStats {
  uint64_t accepted = 0, stale = 0, repeated = 0, empty = 0;
  uint64_t holds = 0;         // times the robot was held for want of a fresh sweep
  double longest_gap_s = 0;   // between two accepted sweeps
  double held_s = 0;          // total time held
};

class ScanWatchdog {
 public:
  explicit ScanWatchdog(ScanWatchdogConfig cfg = {}) : cfg_(cfg) {}
  // True when `scan` may be fused (and it becomes the latest fresh sweep).
  bool accept(const hal::LidarScan& scan, double now_s);
  // Speed scale for motion at now_s (see above); also accounts hold time.
  double speed_factor(double now_s);
  bool stale(double now_s) const;
  double last_fresh_s() const { return last_fresh_s_; }
  const ScanWatchdogStats& stats() const { return stats_; }
  std::string status() const;

 private:
  ScanWatchdogConfig cfg_;
  double last_fresh_s_ = -1;       // agent clock of the last accepted sweep's arrival
  hal::Time last_stamp_{-1};
  bool held_ = false;
  double held_since_s_ = -1;
  ScanWatchdogStats stats_;
};

}  // namespace dvlc::onboard
