#pragma once
// A robot's YAML (config/robots/*.yaml, /etc/dvlc/<robot>.yaml): who it is,
// which HAL backend, the team link, the reasoner, CAN, sensors, motion limits
// and the agent's thresholds. load_robot_config() validates all of it and
// reports every error as "file:line: field: message" with what would be
// valid. Relative paths are relative to the YAML's folder; strings may use
// ${NAME} and ${NAME:-default} from the environment.
//
//   id: 0                      # robot id in the team file (required)
//   name: drone0               # for logs and the state folder (default robot<ID>)
//   hal: sim | hardware        # (required)
//   team: {file, dds_domain, cyclonedds_config, fleet_key_file}
//   sim: {dds_domain, world_timeout_s, actuators: can|link}   # hal: sim only
//   state_dir: ${STATE_DIRECTORY:-/var/lib/dvlc}/drone0
//   prompts_dir: ../../prompts
//   reasoner: {backend: builtin|http|replay, base_url, model, api_key_file,
//              connect_timeout_ms, total_timeout_ms, max_retries, max_concurrency,
//              bbox_format: pixels|pixels_resized|norm1000, image_format: png|jpeg, structured_output,
//              temperature, max_tokens, replay_file, latency_s}
//   can: {...}                 # drivers/canopen/can_config.hpp, checked key by key
//   flight: {driver: mavlink, bind, port, autopilot: HOST:PORT, system_id, component_id,
//            target_system, target_component, frame: local_ned|body_ned, setpoint_rate_hz,
//            heartbeat_timeout_ms, command_timeout_ms}   # a drone on hal: hardware (required there)
//   sensors:
//     lidar: {driver: sim|vlp16, bind, port, min_range, max_range, mount_height}
//     cameras: [{name, device | url, yaw_offset_deg, hfov_deg, width, height, mount_height}]
//     odometry: {source: sim|udp, bind, port, staleness_ms}
//   limits: {geofence: [min_x, min_y, max_x, max_y], max_speed, max_yaw_rate}
//   agent: {policy: dvlc|greedy, <every AgentConfig field by name>,
//           grid: {...}, mapper: {...}, candidates: {g_min, ...}, ...}
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "drivers/canopen/can_config.hpp"
#include "onboard/agent/agent_config.hpp"
#include "onboard/daemon/team_config.hpp"
#include "onboard/reasoning/http_reasoner.hpp"

namespace dvlc::onboard {

enum class HalBackend { Sim, Hardware };
enum class ReasonerBackend { Builtin, Http, Replay };
enum class LidarDriver { Sim, Vlp16 };
enum class OdometrySource { Sim, Udp };
enum class FlightFrame { LocalNed, BodyNed };

struct TeamLinkSettings {
  std::string file;               // team.yaml (resolved path)
  int dds_domain = 0;
  std::string cyclonedds_config;  // "" = Cyclone's defaults
  std::string fleet_key_file;     // "" = the team file's; both "" = unauthenticated
};

struct SimSettings {
  int dds_domain = 1;             // the world's sensor/clock domain (not the team's)
  double world_timeout_s = 30.0;  // configure fails when the world is not seen by then
  bool actuators_over_link = false;  // sim.actuators: link (a manipulator's base and arm without CAN)
};

struct ReasonerSettings {
  ReasonerBackend backend = ReasonerBackend::Builtin;
  std::string base_url, model, api_key_file, replay_file;
  int connect_timeout_ms = 5000;
  int total_timeout_ms = 120000;
  int max_retries = 3;
  int max_concurrency = 2;
  BboxFormat bbox_format = BboxFormat::Pixels;
  ImageFormat image_format = ImageFormat::Png;
  bool structured_output = true;
  double temperature = 0.0;
  int max_tokens = 1024;
  double latency_s = 0.0;  // builtin: modelled latency
};

struct LidarSettings {
  LidarDriver driver = LidarDriver::Sim;
  std::string bind = "0.0.0.0";
  int port = 2368;
  double min_range = 0.3, max_range = 100.0, mount_height = 0.0;
};

struct CameraSettings {
  std::string name;
  std::string device;  // /dev/videoN
  std::string url;     // rtsp://, http://
  double yaw_offset_deg = 0, hfov_deg = 90;
  int width = 320, height = 240;
  double mount_height = 0;
  std::string source() const { return device.empty() ? url : device; }
  hal::CameraInfo info() const;
};

struct OdometrySettings {
  OdometrySource source = OdometrySource::Sim;
  std::string bind = "127.0.0.1";
  int port = 9870;
  int staleness_ms = 200;
};

struct SensorSettings {
  LidarSettings lidar;
  std::vector<CameraSettings> cameras;
  OdometrySettings odometry;
};

// A drone's autopilot over MAVLink 2 on UDP (drivers/flight/mavlink_flight.hpp).
struct FlightSettings {
  std::string bind = "0.0.0.0";
  int port = 14540;            // where the autopilot (or mavlink-router) sends
  std::string autopilot_host;  // "" = reply to where the autopilot's heartbeat comes from
  int autopilot_port = 0;
  int system_id = 1, component_id = 191;    // ours (191 = MAV_COMP_ID_ONBOARD_COMPUTER)
  int target_system = 1, target_component = 1;
  FlightFrame frame = FlightFrame::LocalNed;
  double setpoint_rate_hz = 20;
  int heartbeat_timeout_ms = 1500;
  int command_timeout_ms = 500;
};

struct MotionLimits {
  std::optional<Geofence> geofence;
  double max_speed = 0;     // m/s; default: the team file's max_speed
  double max_yaw_rate = 1.5;  // rad/s
};

struct RobotConfig {
  std::string file;
  int id = 0;
  std::string name;
  HalBackend hal = HalBackend::Sim;
  TeamLinkSettings team;
  SimSettings sim;
  std::string state_dir;
  std::string prompts_dir;
  ReasonerSettings reasoner;
  std::optional<drivers::canopen::CanConfig> can;
  std::optional<FlightSettings> flight;
  SensorSettings sensors;
  MotionLimits limits;
  Policy policy = Policy::Dvlc;
  std::map<std::string, double> agent;  // "candidates.g_min" -> value, as written
};

struct RobotConfigOptions {
  // An unset ${VAR} is an error (the daemon) or a note (--check-config
  // outside systemd, where $CREDENTIALS_DIRECTORY does not exist).
  bool require_environment = true;
};

struct RobotConfigResult {
  RobotConfig config;
  TeamConfig team;                  // the team file it names, loaded
  std::vector<std::string> errors;  // "file:line: field: message"
  std::vector<std::string> notes;   // checks left to start-up
  bool ok() const { return errors.empty(); }
};

RobotConfigResult load_robot_config(const std::string& path, const RobotConfigOptions& options = {});
RobotConfigResult parse_robot_config(const std::string& yaml_text, const std::string& file,
                                     const RobotConfigOptions& options = {});

// The agent's configuration: team-derived defaults (as the in-process runner
// sets them), then the YAML's agent overrides, then the motion limits
// (geofence; speeds capped). A grid not set in the YAML covers the geofence.
AgentConfig to_agent_config(const RobotConfig& robot, const TeamConfig& team);
// The CAN configuration with the motion limits applied to the base.
drivers::canopen::CanConfig effective_can_config(const RobotConfig& robot);
HttpReasonerConfig to_http_reasoner_config(const RobotConfig& robot);

const char* hal_backend_name(HalBackend h);
const char* reasoner_backend_name(ReasonerBackend b);
// One line: "drone0 (id 0, drone) hal=sim reasoner=builtin lidar=vlp16 cameras=4 ...".
std::string summary(const RobotConfig& robot, const TeamConfig& team);

}  // namespace dvlc::onboard
