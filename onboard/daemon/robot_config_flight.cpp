// The `flight:` section of a robot YAML: a drone's autopilot over MAVLink 2
// on UDP (PX4 / ArduPilot, drivers/flight/mavlink_flight.hpp). Required for a
// drone on hal: hardware; an error with hal: sim (the drone flies in
// dvlc-world) and for a robot that is not a drone.
#include <arpa/inet.h>
#include <yaml-cpp/yaml.h>

#include "onboard/daemon/robot_config_parts.hpp"

namespace dvlc::onboard {

namespace {

const std::vector<std::string> kFlightKeys{"driver",        "bind",           "port",
                                           "autopilot",     "system_id",      "component_id",
                                           "target_system", "target_component", "frame",
                                           "setpoint_rate_hz", "heartbeat_timeout_ms", "command_timeout_ms"};
const Range kPort = Range::closed(1, 65535);
const Range kMavId = Range::closed(1, 255);

bool is_ipv4(const std::string& s) {
  in_addr a{};
  return ::inet_pton(AF_INET, s.c_str(), &a) == 1;
}

// "HOST:PORT" with an IPv4 host; false when it is not.
bool split_endpoint(const std::string& s, std::string& host, int& port) {
  const auto colon = s.rfind(':');
  if (colon == std::string::npos || colon + 1 >= s.size()) return false;
  host = s.substr(0, colon);
  const std::string p = s.substr(colon + 1);
  if (p.find_first_not_of("0123456789") != std::string::npos || p.size() > 5) return false;
  port = std::stoi(p);
  return is_ipv4(host) && kPort.contains(port);
}

}  // namespace

void parse_flight_section(ConfigReader& r, const YAML::Node& n, bool hardware, const std::string& robot_type,
                          const SensorSettings& sensors, std::optional<FlightSettings>& out) {
  out.reset();
  if (!robot_type.empty() && robot_type != "drone") {
    r.error(n, "flight", "only for a drone (this robot is a " + robot_type + " in the team file): remove it");
    return;
  }
  if (!hardware) {
    r.error(n, "flight", "only with hal: hardware (with hal: sim the drone flies in dvlc-world): remove it");
    return;
  }
  if (!r.expect_map(n, "flight")) return;
  const size_t errors_before = r.error_count();
  r.check_keys(n, "flight", kFlightKeys);
  FlightSettings f;
  std::string driver;
  r.get_enum(n, "driver", "flight", driver, {"mavlink"}, true);
  if (r.get_string(n, "bind", "flight", f.bind) && !is_ipv4(f.bind))
    r.error(n["bind"], "flight.bind", "`" + f.bind + "` is not an IPv4 address (0.0.0.0 for every interface, 127.0.0.1 for loopback)");
  r.get_int(n, "port", "flight", f.port, kPort);
  std::string ap;
  if (r.get_string(n, "autopilot", "flight", ap) && !split_endpoint(ap, f.autopilot_host, f.autopilot_port))
    r.error(n["autopilot"], "flight.autopilot",
            "`" + ap + "` is not IPV4:PORT (127.0.0.1:14580 for PX4 SITL; the address mavlink-router or MAVProxy "
                       "listens on; leave it out to answer wherever the autopilot's heartbeat comes from)");
  r.get_int(n, "system_id", "flight", f.system_id, kMavId);
  r.get_int(n, "component_id", "flight", f.component_id, kMavId);
  r.get_int(n, "target_system", "flight", f.target_system, kMavId);
  r.get_int(n, "target_component", "flight", f.target_component, Range::closed(0, 255));
  if (f.system_id == f.target_system && f.component_id == f.target_component)
    r.error(n["component_id"] ? n["component_id"] : n, "flight.component_id",
            std::to_string(f.component_id) + " is the autopilot's own (system " + std::to_string(f.target_system) +
                ", component " + std::to_string(f.target_component) +
                "): the companion needs a component id of its own (191, MAV_COMP_ID_ONBOARD_COMPUTER)");
  std::string frame;
  if (r.get_enum(n, "frame", "flight", frame, {"local_ned", "body_ned"}))
    f.frame = frame == "body_ned" ? FlightFrame::BodyNed : FlightFrame::LocalNed;
  r.get_double(n, "setpoint_rate_hz", "flight", f.setpoint_rate_hz, Range::closed(10, 100),
               "Hz (PX4 and ArduPilot leave offboard / guided control when setpoints come slower than ~2 Hz)");
  r.get_int(n, "heartbeat_timeout_ms", "flight", f.heartbeat_timeout_ms, Range::closed(1100, 10000));
  r.get_int(n, "command_timeout_ms", "flight", f.command_timeout_ms, Range::closed(200, 5000));
  const YAML::Node at_port = n["port"] ? n["port"] : n;
  if (sensors.lidar.driver == LidarDriver::Vlp16 && f.port == sensors.lidar.port)
    r.error(at_port, "flight.port", std::to_string(f.port) + " is also sensors.lidar.port: each UDP input needs its own port");
  if (sensors.odometry.source == OdometrySource::Udp && f.port == sensors.odometry.port)
    r.error(at_port, "flight.port", std::to_string(f.port) + " is also sensors.odometry.port: each UDP input needs its own port");
  if (!f.autopilot_host.empty() && f.autopilot_host.rfind("127.", 0) == 0 && f.autopilot_port == f.port)
    r.error(n["autopilot"], "flight.autopilot",
            "port " + std::to_string(f.port) + " on loopback is flight.port itself: dvlcd would send its setpoints to "
            "itself (PX4 SITL listens on 14580 and sends to 14540)");
  if (r.error_count() == errors_before) out = f;
}

}  // namespace dvlc::onboard
