#include "sim_hal/kinematics/diff_drive_body.hpp"

#include <algorithm>
#include <cmath>

#include "sim_hal/kinematics/collision_sweep.hpp"

namespace dvlc::sim {

DiffDriveBody::DiffDriveBody(int robot_id, const hal::Pose& start, DiffDriveParams params)
    : Body(robot_id), params_(params) {
  set_pose(start);
}

void DiffDriveBody::set_pose(const hal::Pose& p) {
  pose_ = p;
  pose_.z = 0;
  v_ = omega_ = 0;
}

Vec2 DiffDriveBody::velocity() const { return {v_ * std::cos(pose_.yaw), v_ * std::sin(pose_.yaw)}; }

void DiffDriveBody::command(double v, double omega) {
  cmd_v_ = std::clamp(v, -params_.max_speed, params_.max_speed);
  cmd_omega_ = std::clamp(omega, -params_.max_yaw_rate, params_.max_yaw_rate);
}

ArmBody& DiffDriveBody::attach_arm(const hal::ArmModel& model, const hal::JointVector& start) {
  arm_ = std::make_unique<ArmBody>(model, start);
  return *arm_;
}

std::optional<Vec3> DiffDriveBody::end_effector() const {
  if (!arm_) return std::nullopt;
  return arm_->end_effector_world(pose_);
}

void DiffDriveBody::step(double dt, World& world) {
  const double dv = params_.max_accel * dt, dw = params_.max_yaw_accel * dt;
  v_ += std::clamp(cmd_v_ - v_, -dv, dv);
  omega_ += std::clamp(cmd_omega_ - omega_, -dw, dw);
  const double yaw_mid = pose_.yaw + omega_ * dt / 2;
  const Vec2 here{pose_.x, pose_.y};
  const Vec2 to{here.x + v_ * dt * std::cos(yaw_mid), here.y + v_ * dt * std::sin(yaw_mid)};
  const SweepResult r = sweep_circle(world, here, to, params_.radius, 0.0, params_.height);
  stats_.distance_m += std::hypot(r.reached.x - here.x, r.reached.y - here.y);
  pose_.x = r.reached.x;
  pose_.y = r.reached.y;
  pose_.yaw = std::remainder(pose_.yaw + omega_ * dt, 2 * M_PI);
  blocked_ = r.blocked;
  if (r.blocked) {
    v_ = 0;
    ++stats_.collisions;
    world.record_collision(robot_id(), r.reached, r.prim);
  }
  if (arm_) arm_->step(dt);
}

}  // namespace dvlc::sim
