#pragma once
// The fault state of a ground robot's actuators (issue 9): hal::Base and
// hal::Arm report ActuatorState::Fault when their drives do (CAN bus-off: the
// master loses the drives' heartbeats; a drive's EMCY / CiA 402 Fault). The
// agent reads it every tick through update():
//   Faulted    a fault appeared: the agent quick-stops, gives up its job and
//              tells the team; from then on it commands nothing.
//   Recovered  after a probe (base: a zero-speed command; arm: hold the current
//              joints, which also resets a drive fault) both were usable (Ready
//              or Moving, not Disabled) for healthy_hold_s: the robot may rejoin.
// While faulted, a probe is sent every probe_period_s and nothing else: no
// command reaches the drives between probes, so a fault is never reset by the
// motion controller's next command, and nothing moves. A drone (Flight) is
// not watched.
#include <cstdint>
#include <string>

#include "hal/actuators.hpp"

namespace dvlc::onboard {

// RobotStateMsg::mode of a robot whose actuators are faulted: teammates do
// not hand it door or pick jobs.
inline constexpr const char* kFaultMode = "fault";

struct ActuatorHealthConfig {
  double probe_period_s = 5.0;  // while faulted: a re-enable attempt this often
  double healthy_hold_s = 2.0;  // usable this long after a probe = recovered
};

struct ActuatorHealthStats {
  uint64_t faults = 0, probes = 0, recoveries = 0;
  double last_fault_s = -1, last_recovery_s = -1;
};

class ActuatorHealth {
 public:
  enum class Event { None, Faulted, Recovered };

  ActuatorHealth(hal::Base* base, hal::Arm* arm, ActuatorHealthConfig cfg = {});
  // Reads the actuators' states at t_s (and sends a probe when one is due).
  Event update(double t_s);
  bool faulted() const { return faulted_; }
  // What failed, e.g. "base: node 1: heartbeat lost ...; arm: fault" ("" when healthy).
  const std::string& reason() const { return reason_; }
  const ActuatorHealthStats& stats() const { return stats_; }
  std::string status() const;

 private:
  std::string current_fault() const;
  bool usable() const;
  void probe();

  hal::Base* base_;
  hal::Arm* arm_;
  ActuatorHealthConfig cfg_;
  bool faulted_ = false;
  std::string reason_;
  double next_probe_s_ = 0;
  double usable_since_s_ = -1;
  bool probed_ = false;
  ActuatorHealthStats stats_;
};

}  // namespace dvlc::onboard
