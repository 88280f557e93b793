#include "drivers/arm/can_arm.hpp"

#include <cmath>
#include <cstdio>

namespace dvlc::drivers {

CanArm::CanArm(canopen::CanopenMaster& master, const canopen::ArmConfig& cfg) : master_(master), cfg_(cfg) {
  for (int i = 0; i < hal::kArmJoints; ++i) {
    auto d = cfg_.joints[i];
    d.mode = cia402::Mode::ProfilePosition;
    d.max_velocity = std::min(d.max_velocity, cfg_.model.joints[i].max_velocity);
    cfg_.joints[i] = d;
    drives_[i] = &master.add_drive(d);
  }
}

void CanArm::configure(hal::Time now, bool enable_when_configured) {
  for (auto* d : drives_) d->configure(now, enable_when_configured);
}

void CanArm::enable(hal::Time now) {
  for (auto* d : drives_) d->enable(now);
}

void CanArm::update(hal::Time /*now*/) {}

bool CanArm::command_joints(const hal::JointVector& q) {
  ++stats_.commands;
  for (int i = 0; i < hal::kArmJoints; ++i) {
    const auto& j = cfg_.model.joints[i];
    if (!(q[i] >= j.lower && q[i] <= j.upper)) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "joint %d target %.3f rad outside [%.3f, %.3f]", i + 1, q[i], j.lower, j.upper);
      last_refusal_ = buf;
      ++stats_.refused;
      return false;
    }
  }
  if (state() == hal::ActuatorState::Fault) {
    // Try to recover (fault reset); the command itself is refused.
    last_refusal_ = "arm in fault: " + fault();
    ++stats_.refused;
    for (auto* d : drives_) d->enable(master_.clock().now());
    return false;
  }
  const auto now = master_.clock().now();
  for (int i = 0; i < hal::kArmJoints; ++i) {
    auto* d = drives_[i];
    if (d->phase() == canopen::DrivePhase::QuickStopped || d->phase() == canopen::DrivePhase::Idle) d->enable(now);
    d->set_target_position(q[i]);
  }
  targets_ = q;
  have_targets_ = true;
  last_refusal_.clear();
  return true;
}

hal::JointVector CanArm::joints() const {
  hal::JointVector q{};
  for (int i = 0; i < hal::kArmJoints; ++i) q[i] = drives_[i]->actual_position();
  return q;
}

void CanArm::stop() {
  ++stats_.stops;
  for (auto* d : drives_) d->quick_stop();
}

void CanArm::set_gripper(bool closed) {
  ++stats_.gripper_commands;
  drives_[hal::kArmJoints - 1]->set_digital_outputs(closed ? kGripperOutputBit : 0);
  gripper_closed_ = closed;
}

bool CanArm::at_target() const {
  if (!have_targets_) return true;
  const auto q = joints();
  for (int i = 0; i < hal::kArmJoints; ++i)
    if (!drives_[i]->target_reached() || std::abs(q[i] - targets_[i]) > cfg_.position_tolerance) return false;
  return true;
}

hal::ActuatorState CanArm::state() const {
  bool all_enabled = true;
  for (const auto* d : drives_) {
    if (d->fault()) return hal::ActuatorState::Fault;
    all_enabled = all_enabled && d->enabled();
  }
  if (!all_enabled) return hal::ActuatorState::Disabled;
  return at_target() ? hal::ActuatorState::Ready : hal::ActuatorState::Moving;
}

std::string CanArm::fault() const {
  std::string s;
  for (const auto* d : drives_)
    if (!d->fault_text().empty()) s += (s.empty() ? "" : "; ") + d->fault_text();
  return s;
}

std::string CanArm::status() const {
  const auto q = joints();
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "can arm %s q=[%.3f %.3f %.3f %.3f %.3f %.3f] gripper=%s commands=%llu refused=%llu", hal::to_string(state()),
                q[0], q[1], q[2], q[3], q[4], q[5], gripper_closed_ ? "closed" : "open",
                static_cast<unsigned long long>(stats_.commands), static_cast<unsigned long long>(stats_.refused));
  std::string s = buf;
  if (!last_refusal_.empty()) s += " last_refusal=\"" + last_refusal_ + "\"";
  for (const auto* d : drives_) s += "\n  " + d->status();
  return s;
}

}  // namespace dvlc::drivers
