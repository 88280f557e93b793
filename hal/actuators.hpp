#pragma once
// Actuator interfaces of the three kinds of body: a ground base, a flying
// body and an arm. Implementations enforce their own limits; commands that
// exceed them are clamped, never passed on.
#include <array>
#include <optional>
#include <string>

#include "hal/types.hpp"

namespace dvlc::hal {

enum class ActuatorState { Disabled, Ready, Moving, Fault };

inline const char* to_string(ActuatorState s) {
  switch (s) {
    case ActuatorState::Disabled: return "disabled";
    case ActuatorState::Ready: return "ready";
    case ActuatorState::Moving: return "moving";
    case ActuatorState::Fault: return "fault";
  }
  return "?";
}

// Differential-drive base: forward speed (m/s) and yaw rate (rad/s).
class Base {
 public:
  virtual ~Base() = default;
  virtual void command(double v, double omega) = 0;
  virtual void stop() = 0;
  virtual ActuatorState state() const = 0;
  virtual double max_speed() const = 0;
  virtual double max_yaw_rate() const = 0;
  // Fault text when state() == Fault.
  virtual std::string fault() const { return {}; }
};

// Holonomic flight: world-frame velocity, climb rate and yaw rate.
class Flight {
 public:
  virtual ~Flight() = default;
  virtual void command(double vx, double vy, double vz, double yaw_rate) = 0;
  virtual void hover() = 0;
  virtual ActuatorState state() const = 0;
  virtual double max_speed() const = 0;
  virtual double max_accel() const = 0;
  // Fault text when state() == Fault.
  virtual std::string fault() const { return {}; }
};

constexpr int kArmJoints = 6;
using JointVector = std::array<double, kArmJoints>;

// Six-joint arm in position mode, with a gripper.
class Arm {
 public:
  virtual ~Arm() = default;
  // Joint targets in radians; the implementation checks joint limits and
  // refuses (returns false) targets outside them.
  virtual bool command_joints(const JointVector& q) = 0;
  virtual JointVector joints() const = 0;
  virtual void stop() = 0;
  virtual void set_gripper(bool closed) = 0;
  virtual bool gripper_closed() const = 0;
  virtual ActuatorState state() const = 0;
};

}  // namespace dvlc::hal
