#include "onboard/agent/actuator_health.hpp"

#include <cstdio>

namespace dvlc::onboard {

ActuatorHealth::ActuatorHealth(hal::Base* base, hal::Arm* arm, ActuatorHealthConfig cfg)
    : base_(base), arm_(arm), cfg_(cfg) {}

std::string ActuatorHealth::current_fault() const {
  std::string s;
  if (base_ && base_->state() == hal::ActuatorState::Fault) {
    const std::string f = base_->fault();
    s = "base: " + (f.empty() ? std::string("fault") : f);
  }
  if (arm_ && arm_->state() == hal::ActuatorState::Fault) s += (s.empty() ? "" : "; ") + std::string("arm: fault");
  return s;
}

bool ActuatorHealth::usable() const {
  auto ok = [](hal::ActuatorState s) { return s == hal::ActuatorState::Ready || s == hal::ActuatorState::Moving; };
  return (!base_ || ok(base_->state())) && (!arm_ || ok(arm_->state()));
}

void ActuatorHealth::probe() {
  ++stats_.probes;
  probed_ = true;
  // Re-enable at zero speed / at the current joints: nothing moves even when
  // the drives come back.
  if (base_) base_->command(0.0, 0.0);
  if (arm_) arm_->command_joints(arm_->joints());
}

ActuatorHealth::Event ActuatorHealth::update(double t_s) {
  const std::string f = current_fault();
  if (!faulted_) {
    if (f.empty()) return Event::None;
    faulted_ = true;
    reason_ = f;
    ++stats_.faults;
    stats_.last_fault_s = t_s;
    next_probe_s_ = t_s + cfg_.probe_period_s;
    usable_since_s_ = -1;
    probed_ = false;
    return Event::Faulted;
  }
  if (probed_ && f.empty() && usable()) {
    if (usable_since_s_ < 0) usable_since_s_ = t_s;
    if (t_s - usable_since_s_ >= cfg_.healthy_hold_s) {
      faulted_ = false;
      reason_.clear();
      ++stats_.recoveries;
      stats_.last_recovery_s = t_s;
      return Event::Recovered;
    }
    return Event::None;
  }
  usable_since_s_ = -1;
  if (!f.empty()) reason_ = f;
  if (t_s >= next_probe_s_) {
    next_probe_s_ = t_s + cfg_.probe_period_s;
    probe();
  }
  return Event::None;
}

std::string ActuatorHealth::status() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "actuators %s faults=%llu probes=%llu recoveries=%llu%s%s",
                faulted_ ? "FAULTED" : "ok", static_cast<unsigned long long>(stats_.faults),
                static_cast<unsigned long long>(stats_.probes), static_cast<unsigned long long>(stats_.recoveries),
                reason_.empty() ? "" : " reason=", reason_.c_str());
  return buf;
}

}  // namespace dvlc::onboard
