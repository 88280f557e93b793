#include "onboard/planning/path_tracker.hpp"

#include <algorithm>
#include <cmath>

namespace dvlc::onboard {

void PathTracker::set(const std::vector<hal::Vec2>& path) {
  pts_.clear();
  cum_.clear();
  s_ = 0;
  for (const auto& p : path) {
    if (!pts_.empty() && std::hypot(p.x - pts_.back().x, p.y - pts_.back().y) < 1e-9) continue;
    cum_.push_back(pts_.empty() ? 0.0 : cum_.back() + std::hypot(p.x - pts_.back().x, p.y - pts_.back().y));
    pts_.push_back(p);
  }
}

double PathTracker::update(hal::Vec2 p, double window) {
  if (pts_.empty()) return 0;
  if (pts_.size() == 1) return std::hypot(p.x - pts_[0].x, p.y - pts_[0].y);
  double best_d = 1e300, best_s = s_;
  for (size_t i = 0; i + 1 < pts_.size(); ++i) {
    if (cum_[i + 1] < s_ - 0.2) continue;
    if (cum_[i] > s_ + window) break;
    const hal::Vec2 a = pts_[i], b = pts_[i + 1];
    const double lx = b.x - a.x, ly = b.y - a.y, l2 = lx * lx + ly * ly;
    double u = l2 > 0 ? ((p.x - a.x) * lx + (p.y - a.y) * ly) / l2 : 0;
    u = std::clamp(u, 0.0, 1.0);
    const double d = std::hypot(a.x + u * lx - p.x, a.y + u * ly - p.y);
    if (d < best_d - 1e-9) {
      best_d = d;
      best_s = cum_[i] + u * (cum_[i + 1] - cum_[i]);
    }
  }
  s_ = std::max(s_, best_s);
  return best_d;
}

hal::Vec2 PathTracker::at(double s) const {
  if (pts_.empty()) return {};
  if (s <= 0) return pts_.front();
  if (s >= length()) return pts_.back();
  const size_t i = static_cast<size_t>(std::upper_bound(cum_.begin(), cum_.end(), s) - cum_.begin()) - 1;
  const double l = cum_[i + 1] - cum_[i];
  const double u = l > 0 ? (s - cum_[i]) / l : 0;
  return {pts_[i].x + u * (pts_[i + 1].x - pts_[i].x), pts_[i].y + u * (pts_[i + 1].y - pts_[i].y)};
}

std::vector<hal::Vec2> PathTracker::slice(double s0, double s1) const {
  std::vector<hal::Vec2> out;
  if (pts_.empty()) return out;
  s0 = std::clamp(s0, 0.0, length());
  s1 = std::clamp(s1, s0, length());
  out.push_back(at(s0));
  for (size_t i = 0; i < pts_.size(); ++i)
    if (cum_[i] > s0 + 1e-9 && cum_[i] < s1 - 1e-9) out.push_back(pts_[i]);
  if (s1 > s0 + 1e-9) out.push_back(at(s1));
  return out;
}

hal::Vec2 PathTracker::tangent(double s) const {
  if (pts_.size() < 2) return {1, 0};
  const hal::Vec2 a = at(std::max(0.0, s - 0.05)), b = at(std::min(length(), s + 0.05));
  const double l = std::hypot(b.x - a.x, b.y - a.y);
  return l > 1e-9 ? hal::Vec2{(b.x - a.x) / l, (b.y - a.y) / l} : hal::Vec2{1, 0};
}

}  // namespace dvlc::onboard
