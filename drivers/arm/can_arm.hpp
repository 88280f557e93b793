#pragma once
// hal::Arm over CANopen: six CiA 402 joint drives in profile position mode on
// a CanopenMaster (new-setpoint handshake, profile velocity from the joint's
// max_velocity). Joint limits of the hal::ArmModel are checked before
// anything is sent: a target outside them is refused whole. The gripper is
// digital output 1 (0x60FE:01, bit 16) of the wrist drive.
//
//   master.poll(now); arm.update(now);   // every cycle, after the master
#include <string>

#include "drivers/canopen/can_config.hpp"
#include "drivers/canopen/canopen_master.hpp"
#include "hal/actuators.hpp"
#include "hal/arm_model.hpp"

namespace dvlc::drivers {

constexpr uint32_t kGripperOutputBit = 1u << 16;

struct CanArmStats {
  uint64_t commands = 0, refused = 0, stops = 0, gripper_commands = 0;
};

class CanArm final : public hal::Arm {
 public:
  CanArm(canopen::CanopenMaster& master, const canopen::ArmConfig& cfg);

  void configure(hal::Time now, bool enable_when_configured = true);
  void enable(hal::Time now);  // every joint drive (held ones, or after a quick stop)
  void update(hal::Time now);

  bool command_joints(const hal::JointVector& q) override;
  hal::JointVector joints() const override;
  void stop() override;
  void set_gripper(bool closed) override;
  bool gripper_closed() const override { return gripper_closed_; }
  hal::ActuatorState state() const override;

  // Why the last command was refused ("joint 2 target 4.000 rad outside [-3.142, 3.142]").
  const std::string& last_refusal() const { return last_refusal_; }
  bool at_target() const;
  hal::JointVector targets() const { return targets_; }
  std::string fault() const;
  const hal::ArmModel& model() const { return cfg_.model; }
  canopen::Cia402Drive& joint(int i) { return *drives_[i]; }
  const CanArmStats& stats() const { return stats_; }
  std::string status() const;

 private:
  canopen::CanopenMaster& master_;
  canopen::ArmConfig cfg_;
  std::array<canopen::Cia402Drive*, hal::kArmJoints> drives_{};
  hal::JointVector targets_{};
  bool have_targets_ = false;
  bool gripper_closed_ = false;
  std::string last_refusal_;
  CanArmStats stats_;
};

}  // namespace dvlc::drivers
