#include "onboard/planning/uniform_bspline.hpp"

#include <algorithm>
#include <cmath>

namespace dvlc::onboard {

std::array<double, 4> bspline_position_basis(double u) {
  const double u2 = u * u, u3 = u2 * u, m = 1 - u;
  return {m * m * m / 6.0, (3 * u3 - 6 * u2 + 4) / 6.0, (-3 * u3 + 3 * u2 + 3 * u + 1) / 6.0, u3 / 6.0};
}

std::array<double, 4> bspline_velocity_basis(double u) {
  const double u2 = u * u, m = 1 - u;
  return {-0.5 * m * m, (9 * u2 - 12 * u) / 6.0, (-9 * u2 + 6 * u + 3) / 6.0, 0.5 * u2};
}

std::array<double, 4> bspline_acceleration_basis(double u) { return {1 - u, 3 * u - 2, 1 - 3 * u, u}; }

hal::Vec2 UniformBspline::eval(double t, int kind) const {
  if (!valid()) return {};
  const int segments = static_cast<int>(ctrl_.size()) - 3;
  const double x = std::clamp(t / dt_, 0.0, static_cast<double>(segments));
  const int i = std::min(segments - 1, static_cast<int>(std::floor(x)));
  const double u = x - i;
  const auto b = kind == 0 ? bspline_position_basis(u) : kind == 1 ? bspline_velocity_basis(u)
                                                                   : bspline_acceleration_basis(u);
  const double scale = kind == 0 ? 1.0 : kind == 1 ? 1.0 / dt_ : 1.0 / (dt_ * dt_);
  hal::Vec2 r;
  for (int k = 0; k < 4; ++k) {
    r.x += b[k] * ctrl_[i + k].x;
    r.y += b[k] * ctrl_[i + k].y;
  }
  return {r.x * scale, r.y * scale};
}

hal::Vec2 UniformBspline::position(double t) const { return eval(t, 0); }
hal::Vec2 UniformBspline::velocity(double t) const { return eval(t, 1); }
hal::Vec2 UniformBspline::acceleration(double t) const { return eval(t, 2); }

double UniformBspline::max_velocity_bound() const {
  double m = 0;
  for (size_t i = 0; i + 1 < ctrl_.size(); ++i)
    m = std::max(m, std::hypot(ctrl_[i + 1].x - ctrl_[i].x, ctrl_[i + 1].y - ctrl_[i].y) / dt_);
  return m;
}

double UniformBspline::max_acceleration_bound() const {
  double m = 0;
  for (size_t i = 0; i + 2 < ctrl_.size(); ++i)
    m = std::max(m, std::hypot(ctrl_[i + 2].x - 2 * ctrl_[i + 1].x + ctrl_[i].x,
                               ctrl_[i + 2].y - 2 * ctrl_[i + 1].y + ctrl_[i].y) /
                        (dt_ * dt_));
  return m;
}

std::array<hal::Vec2, 3> UniformBspline::start_points(hal::Vec2 p, hal::Vec2 v, hal::Vec2 a, double dt) {
  // p = (q0 + 4 q1 + q2) / 6, v = (q2 - q0) / (2 dt), a = (q0 - 2 q1 + q2) / dt^2.
  const double d2 = dt * dt;
  const hal::Vec2 q1{p.x - a.x * d2 / 6.0, p.y - a.y * d2 / 6.0};
  return {hal::Vec2{q1.x - v.x * dt + a.x * d2 / 2.0, q1.y - v.y * dt + a.y * d2 / 2.0}, q1,
          hal::Vec2{q1.x + v.x * dt + a.x * d2 / 2.0, q1.y + v.y * dt + a.y * d2 / 2.0}};
}

}  // namespace dvlc::onboard
