#pragma once
// hal::Base over a DiffDriveBody (in-process path; the CAN path drives the
// same body through simulated CiA 402 drives).
#include "hal/actuators.hpp"
#include "sim_hal/kinematics/diff_drive_body.hpp"

namespace dvlc::sim {

class SimBase final : public hal::Base {
 public:
  explicit SimBase(DiffDriveBody& body) : body_(body) {}
  void command(double v, double omega) override { body_.command(v, omega); }
  void stop() override { body_.stop(); }
  hal::ActuatorState state() const override;
  double max_speed() const override { return body_.params().max_speed; }
  double max_yaw_rate() const override { return body_.params().max_yaw_rate; }
  std::string fault() const override { return {}; }

 private:
  DiffDriveBody& body_;
};

}  // namespace dvlc::sim
