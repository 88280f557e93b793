#pragma once
// The process around the robot: what every dvlcd does whatever it wires
// inside. DaemonShell::run():
//   1. opens the state store and hands the saved history and map to restore_state
//   2. configure  (Unconfigured -> Inactive: buses up, sensors read, no motion)
//   3. activate   (Inactive -> Active: drives enabled), then READY=1
//   4. the control loop: step(now) every control_period, beating the
//      control-loop heartbeat; the watchdog (its own thread, WATCHDOG_USEC)
//      pings only while that heartbeat and every check added by
//      register_health (e.g. the CAN receive path) are fresh
//   5. SIGTERM / SIGINT (or request_stop): STOPPING=1, quick stop, deactivate,
//      cleanup, tell the team, save the state, exit code 0
// A failed configure or activate exits non-zero (systemd restarts it); drives
// are never enabled before activate, so after a restart they stay disabled
// until the daemon is active again.
//
// The hooks are the daemon's wiring (agent, team link, HAL); an empty hook
// does nothing.
#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "hal/clock.hpp"
#include "onboard/daemon/lifecycle.hpp"
#include "onboard/daemon/sd_notify.hpp"
#include "onboard/daemon/state_store.hpp"
#include "onboard/daemon/watchdog.hpp"

namespace dvlc::onboard {

using namespace std::chrono_literals;

struct DaemonHooks {
  std::function<SetupStatus()> configure;
  std::function<SetupStatus()> activate;
  std::function<void()> deactivate;
  std::function<void()> cleanup;
  std::function<void()> quick_stop;
  std::function<void(hal::Time now)> step;  // one control-loop iteration
  std::function<void(Watchdog&)> register_health;
  std::function<void(const std::optional<nlohmann::json>& history, const std::optional<std::vector<uint8_t>>& map)>
      restore_state;
  std::function<void(StateStore&)> save_state;
  std::function<void(const std::string& reason)> tell_team;
  std::function<std::string()> status;  // a short STATUS= text, sent every status_period
};

struct DaemonShellOptions {
  std::string name = "dvlcd";
  std::string state_dir;
  hal::Duration control_period = 20ms;
  hal::Duration loop_stall_limit = 500ms;  // control-loop heartbeat age that stops the watchdog
  hal::Duration status_period = 5s;
  hal::Duration run_for = hal::Duration::zero();  // > 0: stop by itself after this long (tests)
};

class DaemonShell {
 public:
  DaemonShell(DaemonShellOptions options, DaemonHooks hooks, const hal::Clock& clock);

  // Blocks until stopped; the process exit code (0 after a clean stop).
  int run();
  // From any thread (the signal path uses a signalfd, not this).
  void request_stop(const std::string& reason);

  const Lifecycle& lifecycle() const { return lifecycle_; }
  Heartbeat& control_heartbeat() { return control_beat_; }

 private:
  DaemonShellOptions opt_;
  DaemonHooks hooks_;
  const hal::Clock& clock_;
  Lifecycle lifecycle_;
  SdNotifier notifier_;
  Heartbeat control_beat_;
  std::atomic<bool> stop_{false};
  std::string stop_reason_;
  StateStore store_;
};

}  // namespace dvlc::onboard
