#pragma once
// hal::Arm over an ArmBody: position targets within the joint limits (others
// refused), joints move at their velocity limits as the world steps.
#include "hal/actuators.hpp"
#include "sim_hal/kinematics/arm_body.hpp"

namespace dvlc::sim {

class SimArm final : public hal::Arm {
 public:
  explicit SimArm(ArmBody& arm) : arm_(arm) {}
  bool command_joints(const hal::JointVector& q) override { return arm_.set_targets(q); }
  hal::JointVector joints() const override { return arm_.joints(); }
  void stop() override { arm_.stop(); }
  void set_gripper(bool closed) override { arm_.set_gripper(closed); }
  bool gripper_closed() const override { return arm_.gripper_closed(); }
  hal::ActuatorState state() const override {
    return arm_.moving() ? hal::ActuatorState::Moving : hal::ActuatorState::Ready;
  }

 private:
  ArmBody& arm_;
};

}  // namespace dvlc::sim
