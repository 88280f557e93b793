#pragma once
// A global route as a polyline with arc length, and the robot's progress
// along it (monotonic: the progress never moves backwards, and the projection
// searches only a window ahead, so a route that doubles back is followed in
// order).
#include <vector>

#include "hal/types.hpp"

namespace dvlc::onboard {

class PathTracker {
 public:
  void set(const std::vector<hal::Vec2>& path);
  void clear() { *this = PathTracker{}; }
  bool empty() const { return pts_.empty(); }
  const std::vector<hal::Vec2>& points() const { return pts_; }
  double length() const { return cum_.empty() ? 0 : cum_.back(); }
  double progress() const { return s_; }
  double remaining() const { return length() - s_; }
  hal::Vec2 goal() const { return pts_.back(); }

  // Projects p onto the route within a window ahead of the current progress
  // and advances the progress; returns the distance from p to the route.
  double update(hal::Vec2 p, double window = 3.0);
  // Point at arc length s (clamped to the route).
  hal::Vec2 at(double s) const;
  // The route between arc lengths s0 and s1, with the vertices in between.
  std::vector<hal::Vec2> slice(double s0, double s1) const;
  // Unit tangent at arc length s.
  hal::Vec2 tangent(double s) const;

 private:
  std::vector<hal::Vec2> pts_;
  std::vector<double> cum_;
  double s_ = 0;
};

}  // namespace dvlc::onboard
