#include "drivers/arm/can_actuators.hpp"

#include "drivers/can/open_can_bus.hpp"

namespace dvlc::drivers {

CanActuators::CanActuators(hal::CanBus& bus, const canopen::CanConfig& cfg, const hal::Clock& clock,
                           bool enable_when_configured)
    : bus_(bus), clock_(clock), master_(bus, clock, cfg.master) {
  const auto now = clock.now();
  if (cfg.base) {
    base_ = std::make_unique<CanBase>(master_, *cfg.base);
    base_->configure(now, enable_when_configured);
  }
  if (cfg.arm) {
    arm_ = std::make_unique<CanArm>(master_, *cfg.arm);
    arm_->configure(now, enable_when_configured);
  }
}

void CanActuators::enable() {
  const auto now = clock_.now();
  if (base_) base_->enable(now);
  if (arm_) arm_->enable(now);
}

CanActuators::Opened CanActuators::open(const canopen::CanConfig& cfg, const hal::Clock& clock,
                                        bool enable_when_configured) {
  Opened r;
  auto bus = open_can_bus(cfg.bus_uri, clock);
  if (!bus) {
    r.status = bus.status;
    return r;
  }
  if (!cfg.base && !cfg.arm) {
    r.status = SetupStatus::failure("CAN config for " + cfg.bus_uri + " has neither `base` nor `arm`");
    return r;
  }
  r.actuators = std::make_unique<CanActuators>(*bus.bus, cfg, clock, enable_when_configured);
  r.actuators->owned_bus_ = std::move(bus.bus);
  return r;
}

void CanActuators::poll(hal::Time now) {
  master_.poll(now);
  if (base_) base_->update(now);
  if (arm_) arm_->update(now);
}

}  // namespace dvlc::drivers
