#pragma once
// A six-joint arm in position mode: each joint moves towards its target at
// most at its velocity limit (hal::ArmModel), targets outside the joint
// limits are refused, and forward kinematics give the end effector in the
// body frame and, with the base pose, in the world frame.
#include "hal/arm_model.hpp"
#include "sim_hal/world/door_model.hpp"

namespace dvlc::sim {

class ArmBody {
 public:
  explicit ArmBody(hal::ArmModel model, const hal::JointVector& start = {});

  const hal::ArmModel& model() const { return model_; }
  // False (and nothing changes) when q is outside the joint limits.
  bool set_targets(const hal::JointVector& q);
  // Holds the current joint positions.
  void stop() { targets_ = q_; }
  void step(double dt);

  const hal::JointVector& joints() const { return q_; }
  const hal::JointVector& targets() const { return targets_; }
  bool moving() const;
  void set_gripper(bool closed) { gripper_closed_ = closed; }
  bool gripper_closed() const { return gripper_closed_; }

  hal::Transform end_effector_in_body() const { return model_.forward_kinematics(q_); }
  Vec3 end_effector_world(const hal::Pose& base) const;
  // A body-frame transform expressed in the world, for a base at `base`.
  static hal::Transform body_to_world(const hal::Pose& base, const hal::Transform& in_body);

 private:
  hal::ArmModel model_;
  hal::JointVector q_{}, targets_{};
  bool gripper_closed_ = false;
};

}  // namespace dvlc::sim
