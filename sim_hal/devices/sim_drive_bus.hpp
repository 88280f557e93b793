#pragma once
// Several simulated drives sharing one bus membership (a motor controller
// box on the robot's CAN): every received frame is offered to every drive,
// each step advances all of them. base_drives()/arm_drives() build the twins
// of a CanBase/CanArm configuration.
#include <memory>
#include <string>
#include <vector>

#include "drivers/canopen/can_config.hpp"
#include "hal/can_bus.hpp"
#include "sim_hal/devices/sim_cia402_drive.hpp"

namespace dvlc::sim {

class SimDriveBus {
 public:
  explicit SimDriveBus(hal::CanBus& bus) : bus_(bus) {}

  SimCia402Drive& add(const SimDriveConfig& cfg);
  // Left then right wheel drive, matching the base configuration.
  void add_base_drives(const drivers::canopen::BaseConfig& base);
  // Six joint drives, starting at the arm's current joint angles q0.
  void add_arm_drives(const drivers::canopen::ArmConfig& arm, const hal::JointVector& q0 = {});

  // Reads every pending frame, hands it to the drives, then steps them.
  void step(hal::Duration dt);

  SimCia402Drive* drive(uint8_t node);
  SimCia402Drive& at(std::size_t i) { return *drives_.at(i); }
  std::size_t size() const { return drives_.size(); }
  hal::CanBus& bus() { return bus_; }
  std::string status() const;

 private:
  hal::CanBus& bus_;
  std::vector<std::unique_ptr<SimCia402Drive>> drives_;
};

}  // namespace dvlc::sim
