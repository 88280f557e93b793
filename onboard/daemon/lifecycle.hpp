#pragma once
// The daemon's lifecycle, after ros2_control's hardware component lifecycle:
//
//   Unconfigured --configure--> Inactive --activate--> Active
//        ^  <------cleanup------   ^   <---deactivate---  |
//        |                                                 |
//        +------------- error (quick stop first) ----------+
//   any --shutdown--> Finalized
//
//   Unconfigured  nothing open; drives never enabled (also right after a restart)
//   Inactive      buses up, sensors read, drives disabled: no motion
//   Active        drives enabled, the agent may move the robot
//
// A hook that fails leaves the state as it was (a failed activate stays
// Inactive). error() from Active quick-stops before it cleans up;
// shutdown() from Active quick-stops, deactivates and cleans up, then runs
// on_shutdown (tell the team, save the state) and ends in Finalized. Every
// transition is logged (spdlog) and kept in history(). Not thread-safe: the
// daemon's main thread drives it (signals arrive through a self-pipe).
#include <functional>
#include <string>
#include <vector>

#include "drivers/can/setup_status.hpp"

namespace dvlc::onboard {

using drivers::SetupStatus;

enum class LifecycleState { Unconfigured, Inactive, Active, Finalized };
const char* lifecycle_state_name(LifecycleState s);

struct LifecycleHooks {
  std::function<SetupStatus()> on_configure;  // open buses and sensors, configure drives (disabled)
  std::function<SetupStatus()> on_activate;   // enable the drives
  std::function<void()> on_deactivate;        // disable the drives (controlled stop)
  std::function<void()> on_cleanup;           // close buses and sensors
  std::function<void()> on_quick_stop;        // stop all motion now (CiA 402 quick stop)
  std::function<void(const std::string& reason)> on_shutdown;  // tell the team, save state
};

struct LifecycleTransition {
  LifecycleState from = LifecycleState::Unconfigured;
  LifecycleState to = LifecycleState::Unconfigured;
  std::string label;    // configure, activate, deactivate, cleanup, error, shutdown
  bool ok = true;
  std::string message;  // the hook's message on failure, the reason for error/shutdown
};

class Lifecycle {
 public:
  explicit Lifecycle(LifecycleHooks hooks, std::string name = "dvlcd");

  bool configure();
  bool activate();
  bool deactivate();
  bool cleanup();
  void error(const std::string& reason);
  void shutdown(const std::string& reason);

  LifecycleState state() const { return state_; }
  bool motion_allowed() const { return state_ == LifecycleState::Active; }
  const std::vector<LifecycleTransition>& history() const { return history_; }
  uint64_t quick_stops() const { return quick_stops_; }

 private:
  bool step(const std::string& label, LifecycleState from, LifecycleState to,
            const std::function<SetupStatus()>& hook);
  void record(LifecycleTransition t);
  void quick_stop();

  LifecycleHooks hooks_;
  std::string name_;
  LifecycleState state_ = LifecycleState::Unconfigured;
  std::vector<LifecycleTransition> history_;
  uint64_t quick_stops_ = 0;
};

}  // namespace dvlc::onboard
