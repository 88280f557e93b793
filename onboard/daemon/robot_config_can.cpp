// The `can:` section of a robot YAML: every key checked with its line, the
// values read by drivers/canopen's own loader, then the bus URI and the node
// ids checked across drives.
#include <arpa/inet.h>
#include <yaml-cpp/yaml.h>

#include <map>

#include "onboard/daemon/robot_config_parts.hpp"

namespace dvlc::onboard {

namespace {

const std::vector<std::string> kCanKeys{"bus", "master", "base", "arm"};
const std::vector<std::string> kMasterKeys{"node_id", "heartbeat_period_ms", "sdo_timeout_ms",
                                           "node_heartbeat_timeout_ms", "sync_period_ms"};
const std::vector<std::string> kDriveKeys{"gear_ratio",          "counts_per_rev",       "inverted",
                                          "max_velocity",        "acceleration",         "quick_stop_deceleration",
                                          "command_timeout_ms",  "heartbeat_timeout_ms", "command_period_ms",
                                          "enable_timeout_ms"};

std::vector<std::string> plus(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

void check_drive(ConfigReader& r, const YAML::Node& n, const std::string& path) {
  double d = 0;
  bool b = false;
  r.get_double(n, "gear_ratio", path, d, Range::open_closed(0, 10000));
  r.get_double(n, "counts_per_rev", path, d, Range::closed(1, 1e7), "counts");
  r.get_bool(n, "inverted", path, b);
  r.get_double(n, "max_velocity", path, d, Range::open_closed(0, 1000), "rad/s");
  r.get_double(n, "acceleration", path, d, Range::open_closed(0, 1e4), "rad/s^2");
  r.get_double(n, "quick_stop_deceleration", path, d, Range::open_closed(0, 1e5), "rad/s^2");
  double cmd_timeout = drivers::canopen::kCommandTimeout.count() / 1e6;
  double cmd_period = drivers::canopen::kCommandPeriod.count() / 1e6;
  r.get_double(n, "command_timeout_ms", path, cmd_timeout, Range::closed(10, 10000), "ms");
  r.get_double(n, "heartbeat_timeout_ms", path, d, Range::closed(10, 10000), "ms");
  r.get_double(n, "command_period_ms", path, cmd_period, Range::closed(1, 1000), "ms");
  r.get_double(n, "enable_timeout_ms", path, d, Range::closed(10, 60000), "ms");
  if (cmd_period >= cmd_timeout)
    r.error(n["command_period_ms"] ? n["command_period_ms"] : n, ConfigReader::join(path, "command_period_ms"),
            "must be shorter than command_timeout_ms, or the drive quick-stops between two commands");
}

// The node a dotted path ("base.left.node", "arm.nodes[2]") names, for its line.
YAML::Node find_path(YAML::Node n, const std::string& path) {
  size_t i = 0;
  while (i < path.size() && n) {
    const size_t dot = path.find('.', i);
    std::string part = path.substr(i, dot == std::string::npos ? std::string::npos : dot - i);
    i = dot == std::string::npos ? path.size() : dot + 1;
    int index = -1;
    if (const size_t br = part.find('['); br != std::string::npos) {
      index = std::atoi(part.c_str() + br + 1);
      part = part.substr(0, br);
    }
    if (!n.IsMap() || !n[part]) return n;
    n = n[part];
    if (index >= 0 && n.IsSequence() && index < static_cast<int>(n.size())) n = n[index];
  }
  return n;
}

}  // namespace

std::string check_can_bus_uri(const std::string& uri, bool hardware) {
  const std::string forms = "socketcan:IFNAME (socketcan:can0), udp:239.x.y.z:PORT or memory:NAME";
  const auto colon = uri.find(':');
  if (colon == std::string::npos || colon + 1 >= uri.size()) return "`" + uri + "` cannot be parsed: expected " + forms;
  const std::string scheme = uri.substr(0, colon), rest = uri.substr(colon + 1);
  if (scheme == "socketcan") {
    if (rest.size() > 15) return "`" + rest + "` is longer than an interface name can be (15 characters)";
    for (char c : rest)
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
        return "`" + rest + "` is not an interface name (letters, digits, _ - .)";
    return "";
  }
  if (scheme == "udp") {
    const auto c2 = rest.rfind(':');
    if (c2 == std::string::npos) return "`" + uri + "`: expected udp:239.x.y.z:PORT";
    in_addr a{};
    if (::inet_pton(AF_INET, rest.substr(0, c2).c_str(), &a) != 1)
      return "`" + rest.substr(0, c2) + "` is not an IPv4 address: expected udp:239.x.y.z:PORT";
    const uint32_t first = ntohl(a.s_addr) >> 24;
    if (first < 224 || first > 239)
      return "`" + rest.substr(0, c2) + "` is not a multicast group (224.0.0.0 to 239.255.255.255; use 239.x.y.z)";
    const std::string port = rest.substr(c2 + 1);
    char* end = nullptr;
    const long p = std::strtol(port.c_str(), &end, 10);
    if (port.empty() || *end || p < 1 || p > 65535) return "port `" + port + "` must be in [1, 65535]";
    if (hardware) return "a UDP bus is the simulator's virtual CAN; hal: hardware needs socketcan:IFNAME";
    return "";
  }
  if (scheme == "memory")
    return "memory: buses exist only inside one process (tests, dvlc run); a daemon needs " +
           std::string(hardware ? "socketcan:IFNAME" : "udp:239.x.y.z:PORT or socketcan:vcan0");
  return "unknown scheme `" + scheme + "`: expected " + forms;
}

void parse_can_section(ConfigReader& r, const YAML::Node& can, bool hardware, const std::string& robot_type,
                       std::optional<drivers::canopen::CanConfig>& out) {
  if (!r.expect_map(can, "can")) return;
  const size_t errors_before = r.error_count();
  r.check_keys(can, "can", kCanKeys);
  std::string bus = "memory:can0";
  if (r.get_string(can, "bus", "can", bus, true))
    if (auto e = check_can_bus_uri(bus, hardware); !e.empty()) r.error(can["bus"], "can.bus", e);
  int id = 0;
  double d = 0;
  if (const YAML::Node m = can["master"]; m && r.expect_map(m, "can.master")) {
    r.check_keys(m, "can.master", kMasterKeys);
    r.get_int(m, "node_id", "can.master", id, Range::closed(1, 127));
    r.get_double(m, "heartbeat_period_ms", "can.master", d, Range::closed(10, 10000), "ms");
    r.get_double(m, "sdo_timeout_ms", "can.master", d, Range::closed(1, 10000), "ms");
    r.get_double(m, "node_heartbeat_timeout_ms", "can.master", d, Range::closed(10, 10000), "ms");
    r.get_double(m, "sync_period_ms", "can.master", d, Range::closed(0, 1000), "ms");
  }
  const YAML::Node base = can["base"], arm = can["arm"];
  if (base && r.expect_map(base, "can.base")) {
    r.check_keys(base, "can.base", plus(kDriveKeys, {"left", "right", "wheel_radius", "track_width", "max_speed", "max_yaw_rate"}));
    check_drive(r, base, "can.base");
    for (const char* side : {"left", "right"}) {
      const std::string p = std::string("can.base.") + side;
      if (const YAML::Node s = base[side]; s && r.expect_map(s, p)) {
        r.check_keys(s, p, plus(kDriveKeys, {"node"}));
        r.get_int(s, "node", p, id, Range::closed(1, 127));
        check_drive(r, s, p);
      }
    }
    r.get_double(base, "wheel_radius", "can.base", d, Range::open_closed(0, 1), "m");
    r.get_double(base, "track_width", "can.base", d, Range::open_closed(0, 5), "m");
    r.get_double(base, "max_speed", "can.base", d, Range::open_closed(0, 10), "m/s");
    r.get_double(base, "max_yaw_rate", "can.base", d, Range::open_closed(0, 10), "rad/s");
  }
  if (arm && r.expect_map(arm, "can.arm")) {
    r.check_keys(arm, "can.arm", plus(kDriveKeys, {"nodes", "limits", "position_tolerance"}));
    check_drive(r, arm, "can.arm");
    if (const YAML::Node nodes = arm["nodes"]) {
      if (!nodes.IsSequence() || nodes.size() != hal::kArmJoints) {
        r.error(nodes, "can.arm.nodes", "expected a list of 6 node ids (one per joint), each in [1, 127]");
      } else {
        for (size_t i = 0; i < nodes.size(); ++i) {
          int v = 0;
          try {
            v = nodes[i].as<int>();
            if (v < 1 || v > 127) r.error(nodes[i], "can.arm.nodes[" + std::to_string(i) + "]", std::to_string(v) + " is out of range: must be in [1, 127]");
          } catch (const YAML::Exception&) {
            r.error(nodes[i], "can.arm.nodes[" + std::to_string(i) + "]", "expected an integer node id in [1, 127]");
          }
        }
      }
    }
    if (const YAML::Node lim = arm["limits"]) {
      bool shape = lim.IsSequence() && lim.size() == hal::kArmJoints;
      for (size_t i = 0; shape && i < lim.size(); ++i) {
        try {
          const double lo = lim[i][0].as<double>(), hi = lim[i][1].as<double>();
          if (!(lo < hi) || lo < -4 * M_PI || hi > 4 * M_PI)
            r.error(lim[i], "can.arm.limits[" + std::to_string(i) + "]", "needs lower < upper within [-4pi, 4pi] rad");
        } catch (const YAML::Exception&) {
          shape = false;
        }
      }
      if (!shape) r.error(lim, "can.arm.limits", "expected 6 [lower, upper] pairs in radians");
    }
    r.get_double(arm, "position_tolerance", "can.arm", d, Range::open_closed(0, 0.5), "rad");
  }
  if (robot_type == "mobile_manipulator") {
    if (!base) r.error(can, "can.base", "missing: a mobile manipulator drives its wheels over CAN (left and right drives)");
    if (!arm) r.error(can, "can.arm", "missing: a mobile manipulator drives its six arm joints over CAN");
  } else if (robot_type == "drone" && (base || arm)) {
    r.error(base ? base : arm, base ? "can.base" : "can.arm", "a drone has no wheel or arm drives (remove it)");
  }
  if (r.error_count() != errors_before) return;

  // The values, read by the CAN driver's own loader.
  YAML::Emitter e;
  e << can;
  drivers::canopen::CanConfig cfg;
  const auto st = drivers::canopen::parse_can_config(e.c_str(), cfg);
  if (!st) {
    std::string msg = st.message;
    const std::string prefix = "CAN config: ";
    if (msg.rfind(prefix, 0) == 0) msg = msg.substr(prefix.size());
    const auto c = msg.find(": ");
    std::string field = c == std::string::npos ? "can" : msg.substr(0, c);
    if (field.rfind("can.", 0) != 0 && field != "can") field = "can";
    const std::string rest = field.size() > 4 ? field.substr(4) : "";
    r.error(rest.empty() ? can : find_path(can, rest), field, c == std::string::npos ? msg : msg.substr(c + 2));
    return;
  }

  // Node ids: every device on the bus needs its own.
  std::vector<std::pair<int, std::string>> ids{{cfg.master.node_id, "master.node_id"}};
  if (cfg.base) {
    ids.push_back({cfg.base->left.node, "base.left.node"});
    ids.push_back({cfg.base->right.node, "base.right.node"});
  }
  if (cfg.arm)
    for (int i = 0; i < hal::kArmJoints; ++i) ids.push_back({cfg.arm->joints[i].node, "arm.nodes[" + std::to_string(i) + "]"});
  std::map<int, std::string> seen;
  for (const auto& [node, where] : ids) {
    auto [it, fresh] = seen.emplace(node, where);
    if (fresh) continue;
    const YAML::Node at = find_path(can, where);
    const bool written = at.IsScalar();
    r.error(written ? at : can, "can." + where,
            "node id " + std::to_string(node) + (written ? "" : " (default)") + " is also used by can." + it->second +
                " on bus " + cfg.bus_uri + ": each device needs its own node id in [1, 127]");
  }
  out = cfg;
}

}  // namespace dvlc::onboard
