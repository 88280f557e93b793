#pragma once
// A simulated robot: its body added to the World at the scenario start, and
// every hal adapter over it, wired into a hal::RobotHal.
//
//   sim::World world(scenario);
//   auto robot = sim::SimRobot::create(world, sim::SimRobotConfig::for_type(2, sim::BodyType::MobileManipulator));
//   hal::RobotHal& hal = robot->hal();   // clock = the world's sim clock
//   hal.base->command(0.5, 0.0);
//   world.step();                        // or world.run_for(1s)
//   auto scan = hal.lidar->poll();       // rendered at 10 Hz of sim time
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "hal/robot_hal.hpp"
#include "sim_hal/kinematics/diff_drive_body.hpp"
#include "sim_hal/kinematics/drone_body.hpp"
#include "sim_hal/sim_arm.hpp"
#include "sim_hal/sim_base.hpp"
#include "sim_hal/sim_camera.hpp"
#include "sim_hal/sim_flight.hpp"
#include "sim_hal/sim_lidar.hpp"
#include "sim_hal/sim_pose_source.hpp"

namespace dvlc::sim {

struct SimRobotConfig {
  int id = 0;
  BodyType type = BodyType::Drone;
  double lidar_rate_hz = 10.0;
  double camera_rate_hz = 2.0;
  LidarParams lidar;                 // mount_height set by for_type()
  int camera_width = 320, camera_height = 240;
  double camera_mount_height = 0.0;  // above the body's z
  PoseNoise pose_noise;
  DroneParams drone;
  DiffDriveParams base;
  hal::ArmModel arm = hal::ArmModel::default_manipulator();
  hal::JointVector arm_start{0, -2.0, 2.4, -0.4, 1.5708, 0};  // folded over the base

  // Defaults per body: a drone sees from its altitude (1.5 m), the mobile
  // manipulator carries its LiDAR at 0.5 m and its cameras at 1.0 m.
  static SimRobotConfig for_type(int id, BodyType type);
  // z of the body at the start (a drone's altitude, 0 on the ground).
  double body_height() const { return type == BodyType::Drone ? drone.start_altitude : 0.0; }
};

class SimRobot {
 public:
  // Adds the body to `world` at the scenario start of robot cfg.id (or at
  // the origin when the scenario has no such robot). Sensor noise streams
  // derive from world.seed() and the robot id.
  static std::unique_ptr<SimRobot> create(World& world, const SimRobotConfig& cfg);
  static std::unique_ptr<SimRobot> create(World& world, const SimRobotConfig& cfg, const hal::Pose& start);

  hal::RobotHal& hal() { return hal_; }
  const SimRobotConfig& config() const { return cfg_; }
  Body& body() { return *body_; }
  DroneBody* drone() { return drone_; }
  DiffDriveBody* ground() { return ground_; }
  SimPoseSource& pose_source() { return *pose_; }
  SimLidar& lidar() { return *lidar_; }
  SimCamera& camera(size_t i) { return *cameras_.at(i); }  // front, left, back, right

 private:
  SimRobot() = default;

  SimRobotConfig cfg_;
  Body* body_ = nullptr;
  DroneBody* drone_ = nullptr;
  DiffDriveBody* ground_ = nullptr;
  std::unique_ptr<SimPoseSource> pose_;
  std::unique_ptr<SimLidar> lidar_;
  std::vector<std::unique_ptr<SimCamera>> cameras_;
  std::unique_ptr<SimFlight> flight_;
  std::unique_ptr<SimBase> base_;
  std::unique_ptr<SimArm> arm_;
  hal::RobotHal hal_;
};

// Body type per robot id from a team file (config/team.yaml: robots[].id and
// robot_type drone | mobile_manipulator); empty when the file is unreadable.
std::map<int, BodyType> load_team_body_types(const std::string& path);
// config/team.yaml next to the first scenario folder that has one.
std::string default_team_file();
// Without a team file: the paper's team, robots 0 and 1 fly, the others drive.
inline BodyType default_body_type(int id) { return id <= 1 ? BodyType::Drone : BodyType::MobileManipulator; }

}  // namespace dvlc::sim
