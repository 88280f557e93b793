#pragma once
// A daemon's side of the simulator link: the hal:: adapters of one robot fed
// from dvlc-world, in lockstep. Each control cycle:
//
//   auto rr = RemoteRobot::open(cfg, 0, RemoteBody::Drone, cameras, &err);
//   rr->hello("{\"type\":\"drone\"}");
//   if (rr->next_tick(20ms)) {     // the sensors of the tick are in, the clock is at its time
//     agent.tick();                // commands go to rr->hal().flight ...
//     rr->finish_tick();           // commands, then the ack: the world may step
//   }
//
// A manipulator whose base and arm go over CAN (CanActuators) leaves them
// out here (with_actuators = false) and the daemon plugs its own in.
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "hal/robot_hal.hpp"
#include "sim_hal/server/remote_actuators.hpp"
#include "sim_hal/server/remote_clock.hpp"
#include "sim_hal/server/remote_sensors.hpp"
#include "sim_hal/server/sim_link.hpp"

namespace dvlc::sim {

enum class RemoteBody { Drone, MobileManipulator };

struct RemoteRobotConfig {
  SimLinkConfig link;
  int id = 0;
  RemoteBody body = RemoteBody::Drone;
  std::vector<hal::CameraInfo> cameras;  // the YAML's, replaced by the world's geometry
  double lidar_max_range = 20.0, lidar_mount_height = 0.0;
  double max_speed = 1.0, max_accel = 1.0, max_yaw_rate = 1.5;
  double body_radius = 0.3;
  bool with_actuators = true;  // false: base and arm come from elsewhere (CAN)
  hal::ArmModel arm_model = hal::ArmModel::default_manipulator();
};

struct RemoteRobotStats {
  uint64_t ticks = 0, bodies = 0, sweeps = 0, frames = 0, commands = 0, decode_errors = 0;
};

class RemoteRobot {
 public:
  static std::unique_ptr<RemoteRobot> open(const RemoteRobotConfig& cfg, std::string* error);

  hal::RobotHal& hal() { return hal_; }
  RemoteClock& clock() { return clock_; }
  // Announces the robot (again on every restart); the world answers with ticks.
  void hello(const std::string& json);
  // Takes what arrived up to and including the next tick (waiting up to
  // `timeout` for it); true when a tick is due for handling.
  bool next_tick(hal::Duration timeout);
  // Sends the cycle's commands and acks the tick.
  void finish_tick();
  void send_event(const std::string& json);
  void send_status(const std::string& json);
  void send_bye(const std::string& reason);
  uint64_t tick() const { return tick_; }
  bool ended() const { return ended_; }
  const std::string& end_reason() const { return end_reason_; }
  bool world_seen() const { return stats_.ticks > 0; }
  const RemoteRobotStats& stats() const { return stats_; }
  const SimLinkStats& link_stats() const { return link_->stats(); }

 private:
  RemoteRobot() = default;
  void handle(const SimMessage& m);

  RemoteRobotConfig cfg_;
  std::unique_ptr<SimLink> link_;
  RemoteClock clock_;
  RemotePoseSource pose_;
  std::unique_ptr<RemoteLidar> lidar_;
  std::vector<std::unique_ptr<RemoteCamera>> cameras_;
  std::unique_ptr<RemoteFlight> flight_;
  std::unique_ptr<RemoteBase> base_;
  std::unique_ptr<RemoteArm> arm_;
  hal::RobotHal hal_;
  std::deque<SimMessage> queue_;
  uint64_t tick_ = 0;
  bool tick_open_ = false, ended_ = false;
  std::string end_reason_;
  uint64_t sent_ = 0;
  RemoteRobotStats stats_;
};

}  // namespace dvlc::sim
