#include "sim_hal/sim_robot.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "sim_hal/world/scenario_loader.hpp"

namespace dvlc::sim {

SimRobotConfig SimRobotConfig::for_type(int id, BodyType type) {
  SimRobotConfig c;
  c.id = id;
  c.type = type;
  c.lidar.mount_height = type == BodyType::Drone ? 0.0 : 0.5;
  c.camera_mount_height = type == BodyType::Drone ? 0.0 : 1.0;
  return c;
}

std::unique_ptr<SimRobot> SimRobot::create(World& world, const SimRobotConfig& cfg) {
  hal::Pose start;
  for (const auto& r : world.scenario().robots)
    if (r.id == cfg.id) start = {r.x, r.y, 0, r.yaw};
  return create(world, cfg, start);
}

std::unique_ptr<SimRobot> SimRobot::create(World& world, const SimRobotConfig& cfg, const hal::Pose& start) {
  std::unique_ptr<SimRobot> r(new SimRobot());
  r->cfg_ = cfg;
  hal::Pose p = start;
  if (cfg.type == BodyType::Drone) {
    if (p.z == 0) p.z = cfg.drone.start_altitude;
    auto body = std::make_unique<DroneBody>(cfg.id, p, cfg.drone);
    r->drone_ = body.get();
    r->body_ = &world.add_body(std::move(body));
    r->flight_ = std::make_unique<SimFlight>(*r->drone_);
    r->hal_.flight = r->flight_.get();
    r->hal_.body_radius = cfg.drone.radius;
  } else {
    auto body = std::make_unique<DiffDriveBody>(cfg.id, p, cfg.base);
    r->ground_ = body.get();
    ArmBody& arm = r->ground_->attach_arm(cfg.arm, cfg.arm_start);
    r->body_ = &world.add_body(std::move(body));
    r->base_ = std::make_unique<SimBase>(*r->ground_);
    r->arm_ = std::make_unique<SimArm>(arm);
    r->hal_.base = r->base_.get();
    r->hal_.arm = r->arm_.get();
    r->hal_.arm_model = cfg.arm;
    r->hal_.body_radius = cfg.base.radius;
  }
  const uint64_t seed = world.seed();
  r->pose_ = std::make_unique<SimPoseSource>(world, *r->body_, cfg.pose_noise, SensorRng::derive(seed, cfg.id, 1));
  r->lidar_ = std::make_unique<SimLidar>(world, *r->body_, cfg.lidar, SensorRng::derive(seed, cfg.id, 2),
                                         cfg.lidar_rate_hz);
  for (const auto& info : CameraSim::standard_rig(cfg.camera_mount_height, cfg.camera_width, cfg.camera_height))
    r->cameras_.push_back(std::make_unique<SimCamera>(world, *r->body_, info, cfg.camera_rate_hz));
  r->hal_.clock = &world.clock();
  r->hal_.pose = r->pose_.get();
  r->hal_.lidar = r->lidar_.get();
  for (auto& c : r->cameras_) r->hal_.cameras.push_back(c.get());
  return r;
}

std::map<int, BodyType> load_team_body_types(const std::string& path) {
  std::map<int, BodyType> out;
  try {
    const YAML::Node root = YAML::LoadFile(path);
    for (const auto& n : root["robots"]) {
      if (!n["id"] || !n["robot_type"]) continue;
      const std::string t = n["robot_type"].as<std::string>();
      out[n["id"].as<int>()] = t == "drone" ? BodyType::Drone : BodyType::MobileManipulator;
    }
  } catch (const std::exception&) {
    out.clear();
  }
  return out;
}

std::string default_team_file() {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const auto& d : default_scenario_dirs()) {
    const fs::path p = fs::path(d).parent_path() / "team.yaml";
    if (fs::is_regular_file(p, ec)) return p.string();
  }
  return "config/team.yaml";
}

}  // namespace dvlc::sim
