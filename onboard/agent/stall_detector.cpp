#include "onboard/agent/stall_detector.hpp"

#include <cmath>

namespace dvlc::onboard {

std::optional<hal::Vec2> StallDetector::feed(double t_s, hal::Vec2 position, hal::Vec2 commanded) {
  if (std::hypot(commanded.x, commanded.y) < cfg_.min_speed) {
    samples_.clear();
    return std::nullopt;
  }
  samples_.push_back({t_s, position, commanded});
  while (samples_.size() > 1 && t_s - samples_[1].t >= cfg_.window_s) samples_.pop_front();
  const Sample& first = samples_.front();
  if (t_s - first.t < cfg_.window_s || t_s - last_report_ < cfg_.cooldown_s) return std::nullopt;
  if (std::hypot(position.x - first.p.x, position.y - first.p.y) >= cfg_.max_progress) return std::nullopt;
  double dx = 0, dy = 0;
  for (const auto& s : samples_) {
    const double n = std::hypot(s.v.x, s.v.y);
    dx += s.v.x / n;
    dy += s.v.y / n;
  }
  const double n = std::hypot(dx, dy);
  if (n < 1e-9) return std::nullopt;  // pushing back and forth: no side to blame
  last_report_ = t_s;
  samples_.clear();
  const double reach = radius_ + 0.05;
  return hal::Vec2{position.x + dx / n * reach, position.y + dy / n * reach};
}

}  // namespace dvlc::onboard
