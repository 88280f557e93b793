#pragma once
// hal::Flight over MAVLink 2 on UDP, as a companion computer flies a PX4 or
// ArduPilot autopilot in offboard (PX4) / guided (ArduPilot) mode.
//
// poll(now), called from the daemon's loop every few ms (no thread):
//   - reads every datagram waiting on the socket: the autopilot's HEARTBEAT
//     (its sysid = target_system, a flight controller: mode, armed state, and
//     when `autopilot` is not configured, the address replies go to) and its
//     LOCAL_POSITION_NED (kept for status);
//   - sends our HEARTBEAT once per second (MAV_TYPE_ONBOARD_CONTROLLER, so the
//     autopilot sees its companion and, with PX4, keeps offboard available);
//   - streams the velocity setpoint (velocity_setpoint.hpp: ENU -> NED) at
//     setpoint_period, whether or not the vehicle is in offboard mode yet: PX4
//     accepts the switch to OFFBOARD only while setpoints arrive, and both
//     autopilots leave it (failsafe) when they stop for about a second.
// The streamed velocity is zero (hover) when hover() was the last call, when
// no command came within command_timeout (the agent stalled), while the
// autopilot's heartbeat is missing, and (frame BodyNed) while the heading is
// unknown. command() clamps the horizontal speed to max_speed, the climb rate
// to max_climb_rate and the yaw rate to max_yaw_rate; a non-finite command is
// refused (hover).
//
// state(): Fault while no autopilot heartbeat was received within
// heartbeat_timeout (or none ever), with fault() saying which and what to
// check; else Moving while a non-zero velocity is streamed, Ready otherwise.
// Arming, take-off and the switch to OFFBOARD / GUIDED stay with the pilot
// (RC or ground station); status() says what the autopilot reports.
#include <netinet/in.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>

#include "drivers/can/setup_status.hpp"
#include "drivers/flight/autopilot_mode.hpp"
#include "drivers/flight/mavlink_frame_parser.hpp"
#include "drivers/flight/velocity_setpoint.hpp"
#include "hal/actuators.hpp"
#include "hal/clock.hpp"

namespace dvlc::drivers {

using namespace std::chrono_literals;

constexpr uint16_t kMavlinkCompanionPort = 14540;  // PX4 SITL's offboard link sends here
constexpr hal::Duration kMavlinkHeartbeatPeriod = 1s;

struct MavlinkFlightConfig {
  std::string bind_address = "0.0.0.0";
  uint16_t port = kMavlinkCompanionPort;  // 0 = ephemeral (tests)
  // Where setpoints go; empty = to the sender of the autopilot's heartbeat.
  std::string autopilot_address;
  uint16_t autopilot_port = 0;
  uint8_t system_id = 1;  // ours: the vehicle's system id, our own component
  uint8_t component_id = mavlink::kCompIdOnboardComputer;
  uint8_t target_system = 1;
  uint8_t target_component = mavlink::kCompIdAutopilot1;
  mavlink::SetpointFrame frame = mavlink::SetpointFrame::LocalNed;
  hal::Duration setpoint_period = 50ms;  // 20 Hz
  hal::Duration heartbeat_timeout = 1500ms;
  hal::Duration command_timeout = 500ms;
  double max_speed = 1.0;       // m/s, horizontal
  double max_climb_rate = 1.0;  // m/s
  double max_yaw_rate = 1.0;    // rad/s
  double max_accel = 1.0;       // m/s^2 (reported; the autopilot limits acceleration)
};

struct MavlinkFlightStats {
  uint64_t datagrams_in = 0;
  uint64_t autopilot_heartbeats = 0;
  uint64_t other_heartbeats = 0;  // ground stations, other components and systems
  uint64_t local_positions = 0;
  uint64_t heartbeats_sent = 0;
  uint64_t setpoints_sent = 0;
  uint64_t send_errors = 0;
  uint64_t clamped = 0;   // commands over a limit
  uint64_t refused = 0;   // non-finite commands
  uint64_t command_timeouts = 0;
  uint64_t no_heading = 0;  // BodyNed setpoints sent as zero for want of a heading
};

class MavlinkFlight final : public hal::Flight {
 public:
  // The robot's heading in the world frame (BodyNed), nothing when unknown.
  using HeadingSource = std::function<std::optional<double>()>;

  static std::unique_ptr<MavlinkFlight> open(const MavlinkFlightConfig& cfg, const hal::Clock& clock,
                                             SetupStatus& status, HeadingSource heading = {});
  ~MavlinkFlight() override;
  MavlinkFlight(const MavlinkFlight&) = delete;
  MavlinkFlight& operator=(const MavlinkFlight&) = delete;

  void command(double vx, double vy, double vz, double yaw_rate) override;
  void hover() override;
  hal::ActuatorState state() const override;
  double max_speed() const override { return cfg_.max_speed; }
  double max_accel() const override { return cfg_.max_accel; }
  std::string fault() const override;

  void poll(hal::Time now);
  void poll() { poll(clock_.now()); }

  bool wait_readable(hal::Duration timeout) const;
  uint16_t port() const { return port_; }
  bool autopilot_alive() const;
  // From the last autopilot heartbeat (nothing before the first).
  const std::optional<mavlink::AutopilotMode>& autopilot() const { return mode_; }
  const std::optional<mavlink::LocalPositionNed>& local_position() const { return local_position_; }
  // The world-frame velocity being streamed (after clamps and timeouts).
  mavlink::WorldVelocity streamed() const;
  const MavlinkFlightStats& stats() const { return stats_; }
  const mavlink::FrameParserStats& parser_stats() const { return parser_.stats(); }
  // One line that changes only when the link's situation does (for logs).
  std::string link_summary() const;
  std::string status() const;

 private:
  MavlinkFlight(const MavlinkFlightConfig& cfg, const hal::Clock& clock, int fd, uint16_t port, HeadingSource heading);
  void receive(hal::Time now);
  void handle(const mavlink::Frame& f, hal::Time now, const sockaddr_in& from);
  void send(const std::vector<uint8_t>& frame);
  void send_setpoint(hal::Time now);
  mavlink::WorldVelocity streamed_at(hal::Time now) const;
  bool alive_at(hal::Time now) const;
  std::string endpoint() const;

  MavlinkFlightConfig cfg_;
  const hal::Clock& clock_;
  int fd_ = -1;
  uint16_t port_ = 0;
  HeadingSource heading_;
  mavlink::FrameParser parser_;
  std::optional<sockaddr_in> remote_;  // where frames go (none until known)
  uint8_t seq_ = 0;
  hal::Time started_{0};
  std::optional<hal::Time> next_heartbeat_, next_setpoint_;
  std::optional<hal::Time> last_autopilot_heartbeat_;
  std::optional<mavlink::AutopilotMode> mode_;
  std::optional<mavlink::LocalPositionNed> local_position_;
  mavlink::WorldVelocity commanded_;
  std::optional<hal::Time> commanded_at_;  // nothing: hover
  bool timed_out_ = false;
  bool send_now_ = false;
  int last_send_errno_ = 0;
  MavlinkFlightStats stats_;
};

}  // namespace dvlc::drivers
