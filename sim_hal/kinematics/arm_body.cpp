#include "sim_hal/kinematics/arm_body.hpp"

#include <algorithm>
#include <cmath>

namespace dvlc::sim {

ArmBody::ArmBody(hal::ArmModel model, const hal::JointVector& start) : model_(model) {
  for (int i = 0; i < hal::kArmJoints; ++i) q_[i] = std::clamp(start[i], model_.joints[i].lower, model_.joints[i].upper);
  targets_ = q_;
}

bool ArmBody::set_targets(const hal::JointVector& q) {
  if (!model_.within_limits(q)) return false;
  targets_ = q;
  return true;
}

void ArmBody::step(double dt) {
  for (int i = 0; i < hal::kArmJoints; ++i) {
    const double step = model_.joints[i].max_velocity * dt;
    q_[i] += std::clamp(targets_[i] - q_[i], -step, step);
    q_[i] = std::clamp(q_[i], model_.joints[i].lower, model_.joints[i].upper);
  }
}

bool ArmBody::moving() const {
  for (int i = 0; i < hal::kArmJoints; ++i)
    if (std::abs(targets_[i] - q_[i]) > 1e-9) return true;
  return false;
}

hal::Transform ArmBody::body_to_world(const hal::Pose& base, const hal::Transform& in_body) {
  hal::Transform w;
  const double c = std::cos(base.yaw), s = std::sin(base.yaw);
  w.m = {c, -s, 0, base.x, s, c, 0, base.y, 0, 0, 1, base.z, 0, 0, 0, 1};
  return w * in_body;
}

Vec3 ArmBody::end_effector_world(const hal::Pose& base) const {
  const hal::Transform t = body_to_world(base, end_effector_in_body());
  return {t.x(), t.y(), t.z()};
}

}  // namespace dvlc::sim
