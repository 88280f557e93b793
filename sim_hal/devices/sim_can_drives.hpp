#pragma once
// The simulated twin of a robot's CAN actuators: a bus membership opened from
// the same CanConfig (its bus URI) and the CiA 402 drives its base and arm
// configuration name, in a SimDriveBus. The world calls step(dt) and moves
// the wheels and joints from the drives' output_velocity()/output_position().
//
//   auto sim = SimCanDrives::open(cfg, clock);   // cfg.bus_uri "memory:robot1"
//   sim.drives->step(dt);
//   sim.drives->wheel(0)->output_velocity();     // left wheel, rad/s
//   sim.drives->joint(2)->output_position();     // third joint, rad
#include <memory>

#include "drivers/can/setup_status.hpp"
#include "drivers/canopen/can_config.hpp"
#include "sim_hal/devices/sim_drive_bus.hpp"

namespace dvlc::sim {

class SimCanDrives {
 public:
  struct Opened {
    std::unique_ptr<SimCanDrives> drives;  // null on failure
    drivers::SetupStatus status;
  };
  static Opened open(const drivers::canopen::CanConfig& cfg, const hal::Clock& clock,
                     const hal::JointVector& q0 = {});

  void step(hal::Duration dt) { drives_.step(dt); }
  // 0 = left, 1 = right; null without a base.
  SimCia402Drive* wheel(int i);
  // 0..5; null without an arm.
  SimCia402Drive* joint(int i);
  SimDriveBus& drive_bus() { return drives_; }
  std::string status() const { return drives_.status(); }

 private:
  SimCanDrives(std::unique_ptr<hal::CanBus> bus) : bus_(std::move(bus)), drives_(*bus_) {}
  std::unique_ptr<hal::CanBus> bus_;
  SimDriveBus drives_;
  int wheels_ = 0, joints_ = 0;
};

}  // namespace dvlc::sim
