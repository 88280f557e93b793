#pragma once
// Test rig: a CANopen master with a CanBase and/or CanArm on one member of a
// memory bus, the simulated drives on another, all on one manual clock.
#include <functional>
#include <memory>
#include <string>

#include "drivers/arm/can_arm.hpp"
#include "drivers/base/can_base.hpp"
#include "drivers/can/memory_can_bus.hpp"
#include "drivers/canopen/canopen_master.hpp"
#include "hal/manual_clock.hpp"
#include "sim_hal/devices/sim_drive_bus.hpp"

namespace dvlc::test {

using namespace std::chrono_literals;

struct CanRig {
  hal::ManualClock clock;
  drivers::MemoryCanBus master_bus;
  drivers::MemoryCanBus drive_bus;
  drivers::canopen::CanopenMaster master;
  sim::SimDriveBus sims;
  std::unique_ptr<drivers::CanBase> base;
  std::unique_ptr<drivers::CanArm> arm;
  bool master_alive = true;

  explicit CanRig(const std::string& bus_name, drivers::canopen::MasterConfig mc = {})
      : master_bus(bus_name, clock), drive_bus(bus_name, clock), master(master_bus, clock, mc), sims(drive_bus) {}

  drivers::CanBase& add_base(const drivers::canopen::BaseConfig& cfg = drivers::canopen::BaseConfig::defaults()) {
    base = std::make_unique<drivers::CanBase>(master, cfg);
    sims.add_base_drives(cfg);
    base->configure(clock.now());
    return *base;
  }
  drivers::CanArm& add_arm(const drivers::canopen::ArmConfig& cfg = drivers::canopen::ArmConfig::defaults()) {
    arm = std::make_unique<drivers::CanArm>(master, cfg);
    sims.add_arm_drives(cfg);
    arm->configure(clock.now());
    return *arm;
  }

  void step(hal::Duration dt = 5ms) {
    clock.advance(dt);
    sims.step(dt);
    if (!master_alive) return;
    master.poll(clock.now());
    if (base) base->update(clock.now());
    if (arm) arm->update(clock.now());
  }
  void run(hal::Duration d, hal::Duration dt = 5ms) {
    for (hal::Duration t{0}; t < d; t += dt) step(dt);
  }
  // Steps until pred() holds; returns the time it took, or d when it never did.
  hal::Duration run_until(const std::function<bool()>& pred, hal::Duration d, hal::Duration dt = 5ms) {
    for (hal::Duration t{0}; t < d; t += dt) {
      if (pred()) return t;
      step(dt);
    }
    return d;
  }
};

}  // namespace dvlc::test
