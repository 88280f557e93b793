// RobotConfig -> the configurations of the agent, the CAN actuators and the
// HTTP reasoner; names and the one-line summary.
#include <cmath>
#include <cstdio>

#include "onboard/daemon/agent_fields.hpp"
#include "onboard/daemon/robot_config.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kGridMargin = 2.0;  // m of map around the geofence
}

AgentConfig to_agent_config(const RobotConfig& robot, const TeamConfig& team) {
  AgentConfig c;
  c.team = team.descriptions();
  c.leader = team.leader;
  c.policy = robot.policy;
  const TeamMember* me = team.find(robot.id);
  if (me) {
    c.self = me->description;
    // As the in-process runner sets them: a drone's obstacles are what it
    // would hit at its altitude, the ground robot's everything on the floor.
    const bool drone = me->description.robot_type == "drone";
    c.mapper.min_z = drone ? std::max(0.3, me->altitude - 0.4) : 0.1;
    c.mapper.max_z = drone ? me->altitude + 0.3 : 1.3;
    c.astar.inflation_radius = me->radius + 0.1;
    c.local.max_speed = me->max_speed;
    c.local.max_accel = me->max_accel;
    c.local.radius = me->radius;
  } else {
    c.self.id = robot.id;
  }
  if (robot.limits.geofence) {
    const Geofence& g = *robot.limits.geofence;
    c.grid.origin_x = g.min_x - kGridMargin;
    c.grid.origin_y = g.min_y - kGridMargin;
  }
  auto has = [&](const char* k) { return robot.agent.count(k) > 0; };
  if (has("grid.resolution")) c.grid.resolution = robot.agent.at("grid.resolution");
  if (robot.limits.geofence) {
    const Geofence& g = *robot.limits.geofence;
    c.grid.width = static_cast<int>(std::ceil((g.max_x - g.min_x + 2 * kGridMargin) / c.grid.resolution));
    c.grid.height = static_cast<int>(std::ceil((g.max_y - g.min_y + 2 * kGridMargin) / c.grid.resolution));
  }
  c.mapper.voxel = c.grid.resolution;
  for (const auto& [path, value] : robot.agent)
    if (const AgentField* f = find_agent_field(path)) f->set(c, value);
  // Limits below the reasoner: nothing the agent decides exceeds them.
  if (robot.limits.geofence) c.geofence = *robot.limits.geofence;
  if (robot.limits.max_speed > 0) c.local.max_speed = std::min(c.local.max_speed, robot.limits.max_speed);
  c.local.max_yaw_rate = std::min(c.local.max_yaw_rate, robot.limits.max_yaw_rate);
  return c;
}

drivers::canopen::CanConfig effective_can_config(const RobotConfig& robot) {
  drivers::canopen::CanConfig c = robot.can.value_or(drivers::canopen::CanConfig{});
  if (c.base) {
    if (robot.limits.max_speed > 0) c.base->max_speed = std::min(c.base->max_speed, robot.limits.max_speed);
    c.base->max_yaw_rate = std::min(c.base->max_yaw_rate, robot.limits.max_yaw_rate);
  }
  return c;
}

HttpReasonerConfig to_http_reasoner_config(const RobotConfig& robot) {
  const auto& s = robot.reasoner;
  HttpReasonerConfig h;
  h.base_url = s.base_url;
  h.model = s.model;
  h.api_key_file = s.api_key_file;
  h.connect_timeout = std::chrono::milliseconds(s.connect_timeout_ms);
  h.total_timeout = std::chrono::milliseconds(s.total_timeout_ms);
  h.max_retries = s.max_retries;
  h.max_concurrency = s.max_concurrency;
  h.bbox_format = s.bbox_format;
  h.image_format = s.image_format;
  h.structured_output = s.structured_output;
  h.temperature = s.temperature;
  h.max_tokens = s.max_tokens;
  h.virtual_clock = robot.hal == HalBackend::Sim;
  return h;
}

const char* hal_backend_name(HalBackend h) { return h == HalBackend::Hardware ? "hardware" : "sim"; }

const char* reasoner_backend_name(ReasonerBackend b) {
  switch (b) {
    case ReasonerBackend::Builtin: return "builtin";
    case ReasonerBackend::Http: return "http";
    case ReasonerBackend::Replay: return "replay";
  }
  return "?";
}

std::string summary(const RobotConfig& r, const TeamConfig& team) {
  const TeamMember* me = team.find(r.id);
  std::string s = r.name + " (id " + std::to_string(r.id) + ", " + (me ? me->description.robot_type : "?") +
                  ") hal=" + hal_backend_name(r.hal) + " team=" + std::to_string(team.robots.size()) +
                  " robots (domain " + std::to_string(r.team.dds_domain) + ")";
  if (r.hal == HalBackend::Sim) s += " world-domain=" + std::to_string(r.sim.dds_domain);
  s += std::string(" reasoner=") + reasoner_backend_name(r.reasoner.backend);
  if (r.reasoner.backend == ReasonerBackend::Http) s += "(" + r.reasoner.model + ")";
  s += std::string(" lidar=") +
       (r.sensors.lidar.driver == LidarDriver::Vlp16 ? "vlp16:" + std::to_string(r.sensors.lidar.port) : "sim");
  s += " cameras=" + std::to_string(r.sensors.cameras.size());
  s += std::string(" odometry=") +
       (r.sensors.odometry.source == OdometrySource::Udp ? "udp:" + std::to_string(r.sensors.odometry.port) : "sim");
  s += " can=" + (r.can ? r.can->bus_uri : std::string("none"));
  char lim[128];
  std::snprintf(lim, sizeof lim, " max_speed=%.2f m/s", r.limits.max_speed);
  s += lim;
  if (r.limits.geofence) {
    const auto& g = *r.limits.geofence;
    std::snprintf(lim, sizeof lim, " geofence=[%.1f,%.1f,%.1f,%.1f]", g.min_x, g.min_y, g.max_x, g.max_y);
    s += lim;
  }
  s += " state=" + r.state_dir;
  return s;
}

}  // namespace dvlc::onboard
