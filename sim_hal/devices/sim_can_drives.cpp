#include "sim_hal/devices/sim_can_drives.hpp"

#include "drivers/can/open_can_bus.hpp"

namespace dvlc::sim {

SimCanDrives::Opened SimCanDrives::open(const drivers::canopen::CanConfig& cfg, const hal::Clock& clock,
                                        const hal::JointVector& q0) {
  Opened r;
  auto bus = drivers::open_can_bus(cfg.bus_uri, clock);
  if (!bus) {
    r.status = bus.status;
    return r;
  }
  std::unique_ptr<SimCanDrives> s(new SimCanDrives(std::move(bus.bus)));
  if (cfg.base) {
    s->drives_.add_base_drives(*cfg.base);
    s->wheels_ = 2;
  }
  if (cfg.arm) {
    s->drives_.add_arm_drives(*cfg.arm, q0);
    s->joints_ = hal::kArmJoints;
  }
  r.drives = std::move(s);
  return r;
}

SimCia402Drive* SimCanDrives::wheel(int i) {
  return i >= 0 && i < wheels_ ? &drives_.at(static_cast<std::size_t>(i)) : nullptr;
}

SimCia402Drive* SimCanDrives::joint(int i) {
  return i >= 0 && i < joints_ ? &drives_.at(static_cast<std::size_t>(wheels_ + i)) : nullptr;
}

}  // namespace dvlc::sim
