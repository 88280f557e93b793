#include "sim_hal/devices/sim_drive_bus.hpp"

namespace dvlc::sim {

SimCia402Drive& SimDriveBus::add(const SimDriveConfig& cfg) {
  drives_.push_back(std::make_unique<SimCia402Drive>(bus_, cfg));
  return *drives_.back();
}

void SimDriveBus::add_base_drives(const drivers::canopen::BaseConfig& base) {
  add(SimDriveConfig::matching(base.left));
  add(SimDriveConfig::matching(base.right));
}

void SimDriveBus::add_arm_drives(const drivers::canopen::ArmConfig& arm, const hal::JointVector& q0) {
  for (int i = 0; i < hal::kArmJoints; ++i) {
    auto c = SimDriveConfig::matching(arm.joints[i]);
    c.initial_position = q0[i];
    c.seed = 100 + static_cast<uint32_t>(i);
    add(c);
  }
}

void SimDriveBus::step(hal::Duration dt) {
  hal::CanFrame f;
  for (int i = 0; i < 1024 && bus_.receive(f, hal::Duration::zero()) == hal::IoResult::Ok; ++i)
    for (auto& d : drives_) d->handle_frame(f);
  for (auto& d : drives_) d->step(dt);
}

SimCia402Drive* SimDriveBus::drive(uint8_t node) {
  for (auto& d : drives_)
    if (d->node() == node) return d.get();
  return nullptr;
}

std::string SimDriveBus::status() const {
  std::string s = "sim drives on " + bus_.uri() + ":";
  for (const auto& d : drives_) s += "\n  " + d->status();
  return s;
}

}  // namespace dvlc::sim
