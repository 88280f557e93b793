#pragma once
// A uniform cubic B-spline in the plane: control points q_0..q_{n-1}, knot
// interval dt, duration (n - 3) * dt. Position, velocity and acceleration at
// a time, and the control points that start the curve at a given state.
#include <array>
#include <vector>

#include "hal/types.hpp"

namespace dvlc::onboard {

// Basis weights of the four control points of a segment at u in [0, 1].
std::array<double, 4> bspline_position_basis(double u);
std::array<double, 4> bspline_velocity_basis(double u);      // times 1/dt
std::array<double, 4> bspline_acceleration_basis(double u);  // times 1/dt^2

class UniformBspline {
 public:
  UniformBspline() = default;
  UniformBspline(std::vector<hal::Vec2> ctrl, double dt) : ctrl_(std::move(ctrl)), dt_(dt) {}

  bool valid() const { return ctrl_.size() >= 4 && dt_ > 0; }
  double dt() const { return dt_; }
  double duration() const { return valid() ? (ctrl_.size() - 3) * dt_ : 0.0; }
  const std::vector<hal::Vec2>& control_points() const { return ctrl_; }

  // t is clamped to [0, duration()].
  hal::Vec2 position(double t) const;
  hal::Vec2 velocity(double t) const;
  hal::Vec2 acceleration(double t) const;
  // Largest norm of the velocity / acceleration control points: bounds of
  // the curve's speed and acceleration (convex hull property).
  double max_velocity_bound() const;
  double max_acceleration_bound() const;

  // The first three control points for a curve that starts at position p with
  // velocity v and acceleration a.
  static std::array<hal::Vec2, 3> start_points(hal::Vec2 p, hal::Vec2 v, hal::Vec2 a, double dt);

 private:
  hal::Vec2 eval(double t, int kind) const;
  std::vector<hal::Vec2> ctrl_;
  double dt_ = 0;
};

}  // namespace dvlc::onboard
