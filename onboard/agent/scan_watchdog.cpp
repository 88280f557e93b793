#include "onboard/agent/scan_watchdog.hpp"

#include <algorithm>
#include <cstdio>

namespace dvlc::onboard {

bool ScanWatchdog::accept(const hal::LidarScan& scan, double now_s) {
  if (last_stamp_.count() >= 0 && scan.stamp <= last_stamp_) {
    ++stats_.repeated;
    return false;
  }
  if (now_s - hal::to_seconds(scan.stamp) > cfg_.max_age_s) {
    ++stats_.stale;
    return false;
  }
  if (scan.points.empty()) {
    ++stats_.empty;
    return false;
  }
  if (last_fresh_s_ >= 0) stats_.longest_gap_s = std::max(stats_.longest_gap_s, now_s - last_fresh_s_);
  last_stamp_ = scan.stamp;
  last_fresh_s_ = now_s;
  ++stats_.accepted;
  return true;
}

bool ScanWatchdog::stale(double now_s) const {
  return last_fresh_s_ >= 0 && now_s - last_fresh_s_ > cfg_.slow_after_s;
}

double ScanWatchdog::speed_factor(double now_s) {
  // Before the first sweep the robot has not started; nothing to hold.
  double f = 1.0;
  if (last_fresh_s_ >= 0) {
    const double age = now_s - last_fresh_s_;
    if (age >= cfg_.stop_after_s) f = 0.0;
    else if (age > cfg_.slow_after_s) f = (cfg_.stop_after_s - age) / (cfg_.stop_after_s - cfg_.slow_after_s);
  }
  const bool held = f <= 0.0;
  if (held && !held_) {
    ++stats_.holds;
    held_since_s_ = now_s;
  }
  if (!held && held_) stats_.held_s += now_s - held_since_s_;
  held_ = held;
  return std::clamp(f, 0.0, 1.0);
}

std::string ScanWatchdog::status() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "lidar accepted=%llu stale=%llu repeated=%llu empty=%llu holds=%llu held=%.1fs gap=%.2fs%s",
                static_cast<unsigned long long>(stats_.accepted), static_cast<unsigned long long>(stats_.stale),
                static_cast<unsigned long long>(stats_.repeated), static_cast<unsigned long long>(stats_.empty),
                static_cast<unsigned long long>(stats_.holds), stats_.held_s, stats_.longest_gap_s,
                held_ ? " HELD" : "");
  return buf;
}

}  // namespace dvlc::onboard
