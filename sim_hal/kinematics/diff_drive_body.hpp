#pragma once
// A differential-drive ground body (the mobile manipulator's base): forward
// speed and yaw rate commands with speed and acceleration limits, a circular
// footprint blocked by everything standing on the floor (walls, door leaves,
// objects up to its height). It may carry an arm, whose end effector the
// world uses to operate doors.
#include <memory>

#include "sim_hal/kinematics/arm_body.hpp"
#include "sim_hal/world/body.hpp"

namespace dvlc::sim {

struct DiffDriveParams {
  double max_speed = 0.8;      // m/s
  double max_yaw_rate = 1.5;   // rad/s
  double max_accel = 1.5;      // m/s^2
  double max_yaw_accel = 4.0;  // rad/s^2
  double radius = 0.35;
  double height = 1.2;         // footprint from the floor to here
};

class DiffDriveBody final : public Body {
 public:
  DiffDriveBody(int robot_id, const hal::Pose& start, DiffDriveParams params = {});

  BodyType type() const override { return BodyType::MobileManipulator; }
  hal::Pose pose() const override { return pose_; }
  void set_pose(const hal::Pose& p) override;
  double radius() const override { return params_.radius; }
  Vec2 velocity() const override;
  void step(double dt, World& world) override;
  std::optional<Vec3> end_effector() const override;
  bool gripper_closed() const override { return arm_ && arm_->gripper_closed(); }

  // Forward speed and yaw rate; clamped to the limits.
  void command(double v, double omega);
  void stop() { command(0, 0); }
  double speed() const { return v_; }
  double yaw_rate() const { return omega_; }
  bool blocked() const { return blocked_; }
  const DiffDriveParams& params() const { return params_; }

  ArmBody& attach_arm(const hal::ArmModel& model, const hal::JointVector& start = {});
  ArmBody* arm() { return arm_.get(); }
  const ArmBody* arm() const { return arm_.get(); }

 private:
  DiffDriveParams params_;
  hal::Pose pose_;
  double v_ = 0, omega_ = 0, cmd_v_ = 0, cmd_omega_ = 0;
  bool blocked_ = false;
  std::unique_ptr<ArmBody> arm_;
};

}  // namespace dvlc::sim
