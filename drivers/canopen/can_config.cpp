#include "drivers/canopen/can_config.hpp"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

namespace dvlc::drivers::canopen {

BaseConfig BaseConfig::defaults() {
  BaseConfig b;
  b.left.node = 1;
  b.right.node = 2;
  for (DriveConfig* d : {&b.left, &b.right}) {
    d->mode = cia402::Mode::ProfileVelocity;
    d->gear_ratio = 20.0;
    d->max_velocity = 15.0;  // wheel rad/s: 1.5 m/s at r = 0.1 m
    d->acceleration = 20.0;
    d->quick_stop_deceleration = 150.0;
  }
  b.right.inverted = true;  // mirrored motor on the right side
  return b;
}

ArmConfig ArmConfig::defaults() {
  ArmConfig a;
  for (int i = 0; i < hal::kArmJoints; ++i) {
    DriveConfig& d = a.joints[i];
    d.node = static_cast<uint8_t>(11 + i);
    d.mode = cia402::Mode::ProfilePosition;
    d.gear_ratio = 100.0;
    d.max_velocity = a.model.joints[i].max_velocity;
    d.acceleration = 4.0;
    d.quick_stop_deceleration = 20.0;
  }
  return a;
}

namespace {

using Ms = std::chrono::milliseconds;

struct Reader {
  std::string error;
  template <typename T>
  void get(const YAML::Node& n, const char* key, T& out, const std::string& where) {
    if (!error.empty() || !n || !n[key]) return;
    try {
      out = n[key].as<T>();
    } catch (const YAML::Exception& e) {
      error = where + "." + key + ": " + e.what();
    }
  }
  void get_ms(const YAML::Node& n, const char* key, hal::Duration& out, const std::string& where) {
    if (!n || !n[key]) return;
    double v = 0;
    get(n, key, v, where);
    if (error.empty()) out = hal::from_seconds(v / 1000.0);
  }
  void drive(const YAML::Node& n, DriveConfig& d, const std::string& where) {
    if (!n) return;
    int node = d.node;
    get(n, "node", node, where);
    if (node < 1 || node > 127) error = where + ".node: " + std::to_string(node) + " is not a node id 1..127";
    d.node = static_cast<uint8_t>(node);
    common(n, d, where);
  }
  void common(const YAML::Node& n, DriveConfig& d, const std::string& where) {
    get(n, "gear_ratio", d.gear_ratio, where);
    if (n && n["counts_per_rev"]) {
      double cpr = 0;
      get(n, "counts_per_rev", cpr, where);
      d.counts_per_rad = cpr / (2.0 * M_PI);
    }
    get(n, "inverted", d.inverted, where);
    get(n, "max_velocity", d.max_velocity, where);
    get(n, "acceleration", d.acceleration, where);
    get(n, "quick_stop_deceleration", d.quick_stop_deceleration, where);
    get_ms(n, "command_timeout_ms", d.command_timeout, where);
    get_ms(n, "heartbeat_timeout_ms", d.heartbeat_timeout, where);
    get_ms(n, "command_period_ms", d.command_period, where);
    get_ms(n, "enable_timeout_ms", d.enable_timeout, where);
    if (error.empty() && (d.gear_ratio <= 0 || d.counts_per_rad <= 0))
      error = where + ": gear_ratio and counts_per_rev must be positive";
  }
};

}  // namespace

SetupStatus parse_can_config(const std::string& yaml_text, CanConfig& out) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    return SetupStatus::failure(std::string("CAN config: ") + e.what());
  }
  YAML::Node can = root["can"] ? root["can"] : root;
  Reader r;
  r.get(can, "bus", out.bus_uri, "can");
  if (const auto m = can["master"]) {
    int id = out.master.node_id;
    r.get(m, "node_id", id, "can.master");
    out.master.node_id = static_cast<uint8_t>(id);
    r.get_ms(m, "heartbeat_period_ms", out.master.heartbeat_period, "can.master");
    r.get_ms(m, "sdo_timeout_ms", out.master.sdo_timeout, "can.master");
    r.get_ms(m, "node_heartbeat_timeout_ms", out.master.node_heartbeat_timeout, "can.master");
    r.get_ms(m, "sync_period_ms", out.master.sync_period, "can.master");
  }
  if (const auto b = can["base"]) {
    BaseConfig base = out.base ? *out.base : BaseConfig::defaults();
    // Keys directly under base: apply to both wheels, then per wheel.
    r.common(b, base.left, "can.base");
    r.common(b, base.right, "can.base");
    base.right.inverted = !base.left.inverted;
    r.drive(b["left"], base.left, "can.base.left");
    r.drive(b["right"], base.right, "can.base.right");
    r.get(b, "wheel_radius", base.wheel_radius, "can.base");
    r.get(b, "track_width", base.track_width, "can.base");
    r.get(b, "max_speed", base.max_speed, "can.base");
    r.get(b, "max_yaw_rate", base.max_yaw_rate, "can.base");
    if (r.error.empty() && (base.wheel_radius <= 0 || base.track_width <= 0))
      r.error = "can.base: wheel_radius and track_width must be positive";
    out.base = base;
  }
  if (const auto a = can["arm"]) {
    ArmConfig arm = out.arm ? *out.arm : ArmConfig::defaults();
    for (auto& j : arm.joints) r.common(a, j, "can.arm");
    if (const auto nodes = a["nodes"]) {
      if (!nodes.IsSequence() || nodes.size() != hal::kArmJoints) {
        r.error = "can.arm.nodes: expected a list of 6 node ids";
      } else {
        for (int i = 0; i < hal::kArmJoints; ++i) {
          int id = 0;
          try {
            id = nodes[i].as<int>();
          } catch (const YAML::Exception& e) {
            r.error = "can.arm.nodes: " + std::string(e.what());
          }
          if (id < 1 || id > 127) r.error = "can.arm.nodes[" + std::to_string(i) + "]: not a node id 1..127";
          arm.joints[i].node = static_cast<uint8_t>(id);
        }
      }
    }
    if (const auto lim = a["limits"]) {
      if (!lim.IsSequence() || lim.size() != hal::kArmJoints) {
        r.error = "can.arm.limits: expected 6 [lower, upper] pairs in radians";
      } else {
        for (int i = 0; i < hal::kArmJoints && r.error.empty(); ++i) {
          try {
            arm.model.joints[i].lower = lim[i][0].as<double>();
            arm.model.joints[i].upper = lim[i][1].as<double>();
          } catch (const YAML::Exception& e) {
            r.error = "can.arm.limits[" + std::to_string(i) + "]: " + e.what();
          }
        }
      }
    }
    r.get(a, "position_tolerance", arm.position_tolerance, "can.arm");
    out.arm = arm;
  }
  if (!r.error.empty()) return SetupStatus::failure("CAN config: " + r.error);
  return SetupStatus::success();
}

SetupStatus load_can_config(const std::string& path, CanConfig& out) {
  std::ifstream in(path);
  if (!in) return SetupStatus::failure("CAN config: cannot read " + path);
  std::stringstream ss;
  ss << in.rdbuf();
  auto st = parse_can_config(ss.str(), out);
  if (!st) st.message = path + ": " + st.message;
  return st;
}

}  // namespace dvlc::drivers::canopen
