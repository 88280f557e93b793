#pragma once
// Everything a robot's CAN actuators need, built from its CanConfig: the bus
// (opened from the URI), the CANopen master, and the CanBase and/or CanArm
// the configuration asks for. One poll() per control cycle runs them all.
//
//   SteadyClock clock;                       // or the sim's ManualClock
//   canopen::CanConfig cfg;  load_can_config("robot.yaml", cfg);
//   auto act = CanActuators::open(cfg, clock);
//   if (!act.status) { print act.status.message; }
//   act.actuators->poll();                   // every ~5-10 ms
//   hal::Base* base = act.actuators->base(); // null when not configured
#include <memory>

#include "drivers/arm/can_arm.hpp"
#include "drivers/base/can_base.hpp"
#include "drivers/can/setup_status.hpp"
#include "drivers/canopen/can_config.hpp"
#include "drivers/canopen/canopen_master.hpp"
#include "hal/can_bus.hpp"

namespace dvlc::drivers {

class CanActuators {
 public:
  struct Opened {
    std::unique_ptr<CanActuators> actuators;  // null on failure
    SetupStatus status;
  };
  // Opens the bus and starts configuring every drive (asynchronously). With
  // enable_when_configured false the drives are configured and report, but
  // stay disabled until enable() (a daemon's inactive state).
  static Opened open(const canopen::CanConfig& cfg, const hal::Clock& clock, bool enable_when_configured = true);
  // Same on a bus the caller owns (it must outlive this object).
  CanActuators(hal::CanBus& bus, const canopen::CanConfig& cfg, const hal::Clock& clock,
               bool enable_when_configured = true);

  // Enables every drive (at once, or as soon as it is configured).
  void enable();

  void poll(hal::Time now);
  void poll() { poll(clock_.now()); }

  CanBase* base() { return base_.get(); }
  CanArm* arm() { return arm_.get(); }
  canopen::CanopenMaster& master() { return master_; }
  hal::CanBus& bus() { return bus_; }
  std::string status() const { return master_.status(); }

 private:
  std::unique_ptr<hal::CanBus> owned_bus_;
  hal::CanBus& bus_;
  const hal::Clock& clock_;
  canopen::CanopenMaster master_;
  std::unique_ptr<CanBase> base_;
  std::unique_ptr<CanArm> arm_;
};

}  // namespace dvlc::drivers
