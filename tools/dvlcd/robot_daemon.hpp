#pragma once
// The wiring of dvlcd: the HAL its YAML asks for (hal: sim = the simulator
// link's adapters and, for CAN actuators, CanActuators on the UDP bus of the
// world's simulated drives; hal: hardware = CanActuators, Vlp16Lidar,
// VideoCaptureCamera, UdpPoseSource), the reasoner (tools/runner's factory),
// the DDS team link and the same onboard::Agent as the in-process runner.
// DaemonShell calls the hooks (configure, activate, step, quick_stop,
// tell_team, save_state) from its loop.
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/arm/can_actuators.hpp"
#include "drivers/can/realtime_clock.hpp"
#include "drivers/can/steady_clock.hpp"
#include "drivers/flight/mavlink_flight.hpp"
#include "onboard/agent/agent.hpp"
#include "onboard/daemon/daemon_shell.hpp"
#include "onboard/daemon/robot_config.hpp"
#include "onboard/daemon/saved_agent_state.hpp"
#include "onboard/team/authenticated_team_link.hpp"
#include "onboard/team/dds_team_link.hpp"
#include "sim_hal/server/remote_robot.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::tools {

class RobotDaemon {
 public:
  RobotDaemon(onboard::RobotConfig cfg, onboard::TeamConfig team);
  ~RobotDaemon();

  // The hooks of DaemonShell, bound to this daemon.
  onboard::DaemonHooks hooks();
  // The shell's loop period: short against the world (the step waits for ticks).
  hal::Duration control_period() const;

 private:
  drivers::SetupStatus configure();
  drivers::SetupStatus configure_sim();
  drivers::SetupStatus configure_hardware();
  drivers::SetupStatus activate();
  void step(hal::Time now);
  void cycle();  // one agent cycle on the HAL clock
  void quick_stop();
  void tell_team(const std::string& reason);
  void save_state(onboard::StateStore& store);
  void restore_state(const std::optional<nlohmann::json>& history, const std::optional<std::vector<uint8_t>>& map);
  void apply_saved_state();  // into the agent just built
  void on_event(const onboard::AgentEvent& e);
  void poll_teammates();
  void poll_can();  // the CAN master (on its own clock), and the can_rx heartbeat when frames came in
  void poll_flight();  // the MAVLink autopilot link; logs when what it reports changes
  void log_rejections();  // authenticated team link: what it rejected since the last call
  onboard::TeamLink& team_link() { return *link_; }
  nlohmann::json status_json(bool final) const;
  std::string status_line() const;

  onboard::RobotConfig cfg_;
  onboard::TeamConfig team_;
  bool drone_ = true;
  drivers::SteadyClock steady_;
  const hal::Clock* clock_ = &steady_;
  hal::RobotHal hal_;
  std::unique_ptr<sim::RemoteRobot> remote_;
  std::unique_ptr<drivers::CanActuators> can_;
  std::unique_ptr<drivers::MavlinkFlight> flight_;  // a drone on hal: hardware
  std::string flight_note_;  // the autopilot link's last logged summary, and when (a fault is repeated)
  hal::Time flight_warned_{0};
  // Beaten whenever the CAN master took frames in (the watchdog's can_rx
  // check, on the watchdog's clock; null until the shell registers it).
  onboard::Heartbeat can_rx_beat_;
  const hal::Clock* watchdog_clock_ = nullptr;
  uint64_t can_frames_seen_ = 0;
  std::vector<std::unique_ptr<hal::Camera>> cameras_;
  std::unique_ptr<hal::Lidar> lidar_;
  std::unique_ptr<hal::PoseSource> pose_;
  std::unique_ptr<onboard::Reasoner> reasoner_;
  std::unique_ptr<onboard::DdsTeamLink> dds_;
  std::unique_ptr<OperatorTeamLink> link_;
  // With a fleet key (team.fleet_key_file): every teammate's message sealed
  // and checked (onboard/team/authenticated_team_link.hpp) on a clock the
  // fleet shares: the world's sim clock (hal: sim), the system clock (hal:
  // hardware, NTP-synchronised; skew + latency well below AuthOptions::max_age).
  // The operator (dvlc mission, id 99) is accepted as a sender; link_ takes
  // its mission from behind the check: agent -> link_ -> auth_ -> dds_.
  drivers::RealtimeClock realtime_;
  std::unique_ptr<onboard::AuthenticatedTeamLink> auth_;
  uint64_t rejections_logged_ = 0;
  std::unique_ptr<onboard::Agent> agent_;
  std::string reasoner_name_;
  std::optional<std::string> pending_mission_;
  hal::Time next_cycle_{0}, next_status_{0}, next_hello_{0};
  bool stopped_ = false, final_sent_ = false;
  nlohmann::json restored_ = nlohmann::json::object();
  std::optional<onboard::SavedAgentState> saved_;  // until the agent exists
  std::string hello_;
  std::chrono::steady_clock::time_point started_wall_{}, last_tick_wall_{}, next_hello_wall_{};
  bool silence_logged_ = false, timeout_logged_ = false;
};

}  // namespace dvlc::tools
