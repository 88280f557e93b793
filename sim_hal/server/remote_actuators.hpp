#pragma once
// The actuator side of hal:: for a daemon against dvlc-world: commands are
// kept and sent with the tick's ack (RemoteRobot::finish_tick); states come
// back with the body state of the next tick. Limits are clamped here as on
// a real body (hal/actuators.hpp).
#include <algorithm>
#include <cmath>
#include <optional>

#include "hal/actuators.hpp"
#include "hal/arm_model.hpp"
#include "sim_hal/server/sim_wire.hpp"

namespace dvlc::sim {

class RemoteFlight final : public hal::Flight {
 public:
  RemoteFlight(double max_speed, double max_accel) : max_speed_(max_speed), max_accel_(max_accel) {}
  void command(double vx, double vy, double vz, double yaw_rate) override {
    const double s = std::hypot(vx, vy);
    const double k = s > max_speed_ && s > 0 ? max_speed_ / s : 1.0;
    pending_ = FlightCommand{vx * k, vy * k, vz, yaw_rate, false};
  }
  void hover() override { pending_ = FlightCommand{0, 0, 0, 0, true}; }
  hal::ActuatorState state() const override { return moving_ ? hal::ActuatorState::Moving : hal::ActuatorState::Ready; }
  double max_speed() const override { return max_speed_; }
  double max_accel() const override { return max_accel_; }
  std::optional<FlightCommand> take() {
    auto c = pending_;
    pending_.reset();
    return c;
  }
  void feed(const BodyState& b) { moving_ = b.moving; }

 private:
  double max_speed_, max_accel_;
  bool moving_ = false;
  std::optional<FlightCommand> pending_;
};

class RemoteBase final : public hal::Base {
 public:
  RemoteBase(double max_speed, double max_yaw_rate) : max_speed_(max_speed), max_yaw_rate_(max_yaw_rate) {}
  void command(double v, double omega) override {
    pending_ = BaseCommand{std::clamp(v, -max_speed_, max_speed_), std::clamp(omega, -max_yaw_rate_, max_yaw_rate_), false};
  }
  void stop() override { pending_ = BaseCommand{0, 0, true}; }
  hal::ActuatorState state() const override { return moving_ ? hal::ActuatorState::Moving : hal::ActuatorState::Ready; }
  double max_speed() const override { return max_speed_; }
  double max_yaw_rate() const override { return max_yaw_rate_; }
  std::optional<BaseCommand> take() {
    auto c = pending_;
    pending_.reset();
    return c;
  }
  void feed(const BodyState& b) { moving_ = b.moving; }

 private:
  double max_speed_, max_yaw_rate_;
  bool moving_ = false;
  std::optional<BaseCommand> pending_;
};

class RemoteArm final : public hal::Arm {
 public:
  explicit RemoteArm(hal::ArmModel model) : model_(std::move(model)) {}
  bool command_joints(const hal::JointVector& q) override {
    if (!model_.within_limits(q)) return false;
    cmd_.has_target = true;
    cmd_.stop = false;
    cmd_.target = q;
    moving_ = true;  // until the world says otherwise
    dirty_ = true;
    return true;
  }
  hal::JointVector joints() const override { return joints_; }
  void stop() override {
    cmd_.stop = true;
    cmd_.has_target = false;
    dirty_ = true;
  }
  void set_gripper(bool closed) override {
    cmd_.gripper_closed = closed;
    gripper_ = closed;
    dirty_ = true;
  }
  bool gripper_closed() const override { return gripper_; }
  hal::ActuatorState state() const override { return moving_ ? hal::ActuatorState::Moving : hal::ActuatorState::Ready; }
  std::optional<ArmCommand> take() {
    if (!dirty_) return std::nullopt;
    dirty_ = false;
    ArmCommand c = cmd_;
    cmd_.stop = false;
    cmd_.has_target = false;
    return c;
  }
  void feed(const BodyState& b, bool fresh_command) {
    joints_ = b.joints;
    if (!fresh_command) moving_ = b.arm_moving;
    gripper_ = b.gripper_closed || (dirty_ && cmd_.gripper_closed);
  }

 private:
  hal::ArmModel model_;
  ArmCommand cmd_;
  bool dirty_ = false, moving_ = false, gripper_ = false;
  hal::JointVector joints_{};
};

}  // namespace dvlc::sim
