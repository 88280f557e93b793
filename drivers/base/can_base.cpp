#include "drivers/base/can_base.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dvlc::drivers {

WheelSpeeds base_inverse_kinematics(const canopen::BaseConfig& c, double v, double omega) {
  const double half = c.track_width / 2.0;
  return {(v - omega * half) / c.wheel_radius, (v + omega * half) / c.wheel_radius};
}

Twist base_forward_kinematics(const canopen::BaseConfig& c, const WheelSpeeds& w) {
  return {c.wheel_radius * (w.left + w.right) / 2.0, c.wheel_radius * (w.right - w.left) / c.track_width};
}

CanBase::CanBase(canopen::CanopenMaster& master, const canopen::BaseConfig& cfg)
    : master_(master), cfg_(cfg), left_(master.add_drive(cfg.left)), right_(master.add_drive(cfg.right)) {}

void CanBase::configure(hal::Time now, bool enable_when_configured) {
  left_.configure(now, enable_when_configured);
  right_.configure(now, enable_when_configured);
}

void CanBase::enable(hal::Time now) {
  for (auto* d : {&left_, &right_}) {
    ++stats_.enables;
    d->enable(now);
  }
}

void CanBase::update(hal::Time now) {
  ++stats_.updates;
  const Twist t = base_forward_kinematics(cfg_, measured_wheels());
  if (have_update_ && now > odom_.stamp) {
    const double dt = hal::to_seconds(now - odom_.stamp);
    const double yaw_mid = odom_.yaw + t.omega * dt / 2.0;
    odom_.x += t.v * std::cos(yaw_mid) * dt;
    odom_.y += t.v * std::sin(yaw_mid) * dt;
    odom_.yaw = std::remainder(odom_.yaw + t.omega * dt, 2.0 * M_PI);
    odom_.distance += std::abs(t.v) * dt;
  }
  odom_.v = t.v;
  odom_.omega = t.omega;
  odom_.stamp = now;
  have_update_ = true;
}

WheelSpeeds CanBase::measured_wheels() const { return {left_.actual_velocity(), right_.actual_velocity()}; }

void CanBase::reset_odometry(const hal::Pose& p) {
  odom_.x = p.x;
  odom_.y = p.y;
  odom_.yaw = p.yaw;
  odom_.distance = 0;
}

void CanBase::command(double v, double omega) {
  ++stats_.commands;
  double cv = std::clamp(v, -cfg_.max_speed, cfg_.max_speed);
  double cw = std::clamp(omega, -cfg_.max_yaw_rate, cfg_.max_yaw_rate);
  if (!std::isfinite(cv) || !std::isfinite(cw)) cv = cw = 0;
  WheelSpeeds w = base_inverse_kinematics(cfg_, cv, cw);
  // A wheel above its drive's limit: scale both, keeping the curvature.
  const double lim = std::min(cfg_.left.max_velocity, cfg_.right.max_velocity);
  const double peak = std::max(std::abs(w.left), std::abs(w.right));
  if (peak > lim) {
    const double k = lim / peak;
    w.left *= k;
    w.right *= k;
    cv *= k;
    cw *= k;
  }
  if (cv != v || cw != omega) ++stats_.clamped;
  cmd_ = {cv, cw};
  const auto now = master_.clock().now();
  for (auto* d : {&left_, &right_})
    if (d->phase() != canopen::DrivePhase::Enabled && d->phase() != canopen::DrivePhase::Configuring &&
        d->phase() != canopen::DrivePhase::Enabling) {
      ++stats_.enables;
      d->enable(now);
    }
  left_.set_target_velocity(w.left);
  right_.set_target_velocity(w.right);
}

void CanBase::stop() {
  ++stats_.stops;
  cmd_ = {};
  left_.quick_stop();
  right_.quick_stop();
}

hal::ActuatorState CanBase::state() const {
  if (left_.fault() || right_.fault()) return hal::ActuatorState::Fault;
  if (!left_.enabled() || !right_.enabled()) {
    return left_.phase() == canopen::DrivePhase::QuickStopped && right_.phase() == canopen::DrivePhase::QuickStopped
               ? hal::ActuatorState::Ready
               : hal::ActuatorState::Disabled;
  }
  const auto w = measured_wheels();
  const bool moving = cmd_.v != 0 || cmd_.omega != 0 || std::abs(w.left) > 1e-3 || std::abs(w.right) > 1e-3;
  return moving ? hal::ActuatorState::Moving : hal::ActuatorState::Ready;
}

std::string CanBase::fault() const {
  std::string s = left_.fault_text();
  if (!right_.fault_text().empty()) s += (s.empty() ? "" : "; ") + right_.fault_text();
  return s;
}

std::string CanBase::status() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "can base %s cmd v=%.3f w=%.3f odom x=%.3f y=%.3f yaw=%.3f v=%.3f w=%.3f commands=%llu clamped=%llu "
                "stops=%llu",
                hal::to_string(state()), cmd_.v, cmd_.omega, odom_.x, odom_.y, odom_.yaw, odom_.v, odom_.omega,
                static_cast<unsigned long long>(stats_.commands), static_cast<unsigned long long>(stats_.clamped),
                static_cast<unsigned long long>(stats_.stops));
  std::string s = buf;
  s += "\n  left " + left_.status() + "\n  right " + right_.status();
  return s;
}

}  // namespace dvlc::drivers
