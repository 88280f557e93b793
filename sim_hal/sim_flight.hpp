#pragma once
// hal::Flight over a DroneBody: world-frame velocity commands, clamped by the
// body's limits.
#include "hal/actuators.hpp"
#include "sim_hal/kinematics/drone_body.hpp"

namespace dvlc::sim {

class SimFlight final : public hal::Flight {
 public:
  explicit SimFlight(DroneBody& body) : body_(body) {}
  void command(double vx, double vy, double vz, double yaw_rate) override { body_.command(vx, vy, vz, yaw_rate); }
  void hover() override { body_.hover(); }
  hal::ActuatorState state() const override;
  double max_speed() const override { return body_.params().max_speed; }
  double max_accel() const override { return body_.params().max_accel; }

 private:
  DroneBody& body_;
};

}  // namespace dvlc::sim
