#include "onboard/daemon/robot_config.hpp"

#include <arpa/inet.h>
#include <sys/stat.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "onboard/daemon/agent_fields.hpp"
#include "onboard/daemon/config_reader.hpp"
#include "onboard/daemon/robot_config_parts.hpp"
#include "onboard/reasoning/prompt_library.hpp"
#include "onboard/team/auth_envelope.hpp"

namespace dvlc::onboard {

namespace fs = std::filesystem;

namespace {

// Checks of configured paths that never throw: a path the file system
// refuses (too long, not permitted) is simply not there, and the
// configuration error says so with its line (fuzzing found a prompts_dir of
// 600 characters ending the daemon in std::filesystem::filesystem_error).
bool path_exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}
bool is_folder(const fs::path& p) {
  std::error_code ec;
  return fs::is_directory(p, ec);
}
bool is_file(const fs::path& p) {
  std::error_code ec;
  return fs::is_regular_file(p, ec);
}

const std::vector<std::string> kTopKeys{"id",          "name",     "hal", "team",    "sim",    "state_dir",
                                        "prompts_dir", "reasoner", "can", "sensors", "limits", "agent",
                                        "flight"};
const std::vector<std::string> kTeamKeys{"file", "dds_domain", "cyclonedds_config", "fleet_key_file"};
const std::vector<std::string> kSimKeys{"dds_domain", "world_timeout_s", "actuators"};
const std::vector<std::string> kReasonerKeys{"backend",          "base_url",    "model",      "api_key_file",
                                             "connect_timeout_ms", "total_timeout_ms", "max_retries",
                                             "max_concurrency",  "bbox_format", "image_format",
                                             "structured_output", "temperature", "max_tokens",  "replay_file",
                                             "latency_s"};
const std::vector<std::string> kSensorKeys{"lidar", "cameras", "odometry"};
const std::vector<std::string> kLidarKeys{"driver", "bind", "port", "min_range", "max_range", "mount_height"};
const std::vector<std::string> kCameraKeys{"name", "device", "url", "yaw_offset_deg", "hfov_deg", "width", "height",
                                           "mount_height"};
const std::vector<std::string> kOdometryKeys{"source", "bind", "port", "staleness_ms"};
const std::vector<std::string> kLimitKeys{"geofence", "max_speed", "max_yaw_rate"};
constexpr int kMaxCameras = 4;  // the panorama holds up to four images
const Range kDomain = Range::closed(0, 232);
const Range kPort = Range::closed(1, 65535);

struct Parser {
  ConfigReader& r;
  RobotConfigResult& res;
  RobotConfigOptions opt;
  fs::path base_dir;
  const TeamMember* member = nullptr;

  RobotConfig& c() { return res.config; }
  bool hardware() const { return res.config.hal == HalBackend::Hardware; }

  // Expands ${...} and makes a relative path relative to the YAML's folder.
  std::string path_of(const YAML::Node& parent, const std::string& key, const std::string& field, bool& resolved) {
    std::string raw;
    resolved = false;
    if (!r.get_string(parent, key, "", raw)) return "";
    std::string v = r.expand(raw, parent[key], field, opt.require_environment, resolved);
    if (!v.empty() && fs::path(v).is_relative()) v = (base_dir / v).lexically_normal().string();
    return v;
  }

  void top(const YAML::Node& root) {
    r.check_keys(root, "", kTopKeys);
    r.get_int(root, "id", "", c().id, Range::closed(0, 255), true);
    c().name = "robot" + std::to_string(c().id);
    r.get_string(root, "name", "", c().name);
    std::string hal;
    if (r.get_enum(root, "hal", "", hal, {"sim", "hardware"}, true))
      c().hal = hal == "hardware" ? HalBackend::Hardware : HalBackend::Sim;
    team(root["team"], root);
    sim(root["sim"]);
    if (!hardware() && c().sim.dds_domain == c().team.dds_domain) {
      const YAML::Node at = root["sim"] && root["sim"].IsMap() && root["sim"]["dds_domain"] ? root["sim"]["dds_domain"] : root;
      r.error(at, "sim.dds_domain", std::to_string(c().sim.dds_domain) +
                                        " is also team.dds_domain: the world's sensor traffic needs a domain of its "
                                        "own (e.g. team 0, sim 1)");
    }
    dirs(root);
    if (const YAML::Node n = root["reasoner"]) reasoner(n);
    if (const YAML::Node n = root["can"]) {
      parse_can_section(r, n, hardware(), member ? member->description.robot_type : "", c().can);
    } else if (member && member->description.robot_type == "mobile_manipulator" && !c().sim.actuators_over_link) {
      r.error(root, "can", "missing: a mobile manipulator drives its base and arm over CAN (can.bus, can.base, can.arm)");
    }
    sensors(root["sensors"]);
    const std::string type = member ? member->description.robot_type : "";
    if (const YAML::Node n = root["flight"]) {
      parse_flight_section(r, n, hardware(), type, c().sensors, c().flight);
    } else if (hardware() && type == "drone") {
      r.error(root, "flight", "missing: a drone on hal: hardware flies through its autopilot (flight: {driver: mavlink, "
                              "port: 14540, autopilot: 127.0.0.1:14580} for PX4 SITL)");
    }
    limits(root["limits"]);
    if (const YAML::Node n = root["agent"]) agent(n);
  }

  void team(const YAML::Node& t, const YAML::Node& root) {
    bool resolved = true;
    if (t && r.expect_map(t, "team")) {
      r.check_keys(t, "team", kTeamKeys);
      c().team.file = path_of(t, "file", "team.file", resolved);
      r.get_int(t, "dds_domain", "team", c().team.dds_domain, kDomain);
      bool cres = false;
      c().team.cyclonedds_config = path_of(t, "cyclonedds_config", "team.cyclonedds_config", cres);
      if (cres && !c().team.cyclonedds_config.empty() && !is_file(c().team.cyclonedds_config))
        r.error(t["cyclonedds_config"], "team.cyclonedds_config",
                c().team.cyclonedds_config + " does not exist (config/cyclonedds.xml for loopback, "
                                             "config/cyclonedds-hosts.xml for separate hosts)");
      bool kres = false;  // the fleet key (authenticated team messages); default: the team file's
      c().team.fleet_key_file = path_of(t, "fleet_key_file", "team.fleet_key_file", kres);
      if (kres && !c().team.fleet_key_file.empty())
        if (auto k = read_fleet_key(c().team.fleet_key_file); !k.ok()) r.error(t["fleet_key_file"], "team.fleet_key_file", k.error);
    }
    if (c().team.file.empty()) {
      for (const fs::path& p : {base_dir / "team.yaml", base_dir / ".." / "team.yaml"})
        if (path_exists(p)) {
          c().team.file = p.lexically_normal().string();
          break;
        }
      if (c().team.file.empty()) c().team.file = default_team_file();
    }
    if (!resolved) return;
    if (!path_exists(c().team.file)) {
      r.error(t && t["file"] ? t["file"] : root, "team.file", c().team.file + " does not exist (the team file, config/team.yaml)");
      return;
    }
    auto tr = load_team_config(c().team.file);
    res.team = tr.team;
    if (c().team.fleet_key_file.empty()) c().team.fleet_key_file = tr.team.fleet_key_file;
    if (!tr.ok()) {
      for (auto& e : tr.errors) res.errors.push_back(std::move(e));
      return;
    }
    member = res.team.find(c().id);
    if (!member) {
      std::string ids;
      for (const auto& m : res.team.robots) ids += (ids.empty() ? "" : ", ") + std::to_string(m.description.id);
      r.error(root["id"], "id", std::to_string(c().id) + " is not a robot of the team file " + c().team.file +
                                    " (ids there: " + ids + ")");
    }
  }

  void sim(const YAML::Node& s) {
    if (!s) return;
    if (hardware()) {
      r.error(s, "sim", "only with hal: sim (remove it for hal: hardware)");
      return;
    }
    if (!r.expect_map(s, "sim")) return;
    r.check_keys(s, "sim", kSimKeys);
    r.get_int(s, "dds_domain", "sim", c().sim.dds_domain, kDomain);
    r.get_double(s, "world_timeout_s", "sim", c().sim.world_timeout_s, Range::open_closed(0, 3600), "s");
    if (const YAML::Node a = s["actuators"]) {
      const std::string v = a.IsScalar() ? a.as<std::string>() : "";
      if (v == "link") c().sim.actuators_over_link = true;
      else if (v != "can") r.error(a, "sim.actuators", "'" + v + "' is not valid: can (the simulated drives over the CAN bus, default) or link (the simulator link)");
    }
  }

  void dirs(const YAML::Node& root) {
    bool resolved = true;
    if (root["state_dir"]) {
      c().state_dir = path_of(root, "state_dir", "state_dir", resolved);
    } else {
      const char* sd = std::getenv("STATE_DIRECTORY");
      c().state_dir = std::string(sd && *sd ? sd : "/var/lib/dvlc") + "/" + c().name;
    }
    if (resolved && path_exists(c().state_dir) && !is_folder(c().state_dir))
      r.error(root["state_dir"] ? root["state_dir"] : root, "state_dir", c().state_dir + " exists but is not a folder");
    if (root["prompts_dir"]) {
      c().prompts_dir = path_of(root, "prompts_dir", "prompts_dir", resolved);
      if (!resolved) return;
      if (!is_folder(c().prompts_dir)) {
        r.error(root["prompts_dir"], "prompts_dir",
                "folder " + c().prompts_dir + " is missing (prompts/ in the source tree, share/dvlc/prompts when installed)");
        return;
      }
    } else {
      std::vector<std::string> tried;
      c().prompts_dir = PromptLibrary::find_dir("", &tried);
      if (c().prompts_dir.empty()) {
        std::string t;
        for (const auto& s : tried) t += (t.empty() ? "" : ", ") + s;
        r.error(root, "prompts_dir", "not set and no prompts folder found (looked in " + t + ")");
        return;
      }
    }
    std::string err;
    if (!PromptLibrary::load(c().prompts_dir, &err))
      r.error(root["prompts_dir"] ? root["prompts_dir"] : root, "prompts_dir", err);
  }

  void key_file(const YAML::Node& n, const std::string& path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
      r.error(n, "reasoner.api_key_file", path + " does not exist (the VLM API key, one line; with systemd "
                                                 "LoadCredential=vlm-key:/etc/dvlc/vlm.key and ${CREDENTIALS_DIRECTORY}/vlm-key)");
      return;
    }
    if (!S_ISREG(st.st_mode)) {
      r.error(n, "reasoner.api_key_file", path + " is not a regular file");
      return;
    }
    if (st.st_mode & 077) {
      char mode[8];
      std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
      r.error(n, "reasoner.api_key_file", path + " has group/other permissions (mode " + mode + "): chmod 600 " + path);
    }
  }

  void reasoner(const YAML::Node& n) {
    if (!r.expect_map(n, "reasoner")) return;
    r.check_keys(n, "reasoner", kReasonerKeys);
    auto& s = c().reasoner;
    std::string b = "builtin";
    r.get_enum(n, "backend", "reasoner", b, {"builtin", "http", "replay"});
    s.backend = b == "http" ? ReasonerBackend::Http : b == "replay" ? ReasonerBackend::Replay : ReasonerBackend::Builtin;
    r.get_string(n, "base_url", "reasoner", s.base_url, s.backend == ReasonerBackend::Http);
    r.get_string(n, "model", "reasoner", s.model, s.backend == ReasonerBackend::Http);
    if (!s.base_url.empty() && s.base_url.rfind("http://", 0) != 0 && s.base_url.rfind("https://", 0) != 0)
      r.error(n["base_url"], "reasoner.base_url", "`" + s.base_url + "` must start with http:// or https:// (e.g. http://127.0.0.1:8000/v1)");
    bool resolved = false;
    s.api_key_file = path_of(n, "api_key_file", "reasoner.api_key_file", resolved);
    if (resolved && !s.api_key_file.empty()) key_file(n["api_key_file"], s.api_key_file);
    r.get_int(n, "connect_timeout_ms", "reasoner", s.connect_timeout_ms, Range::closed(100, 600000));
    r.get_int(n, "total_timeout_ms", "reasoner", s.total_timeout_ms, Range::closed(1000, 3600000));
    if (s.total_timeout_ms < s.connect_timeout_ms)
      r.error(n["total_timeout_ms"] ? n["total_timeout_ms"] : n, "reasoner.total_timeout_ms", "must not be shorter than connect_timeout_ms");
    r.get_int(n, "max_retries", "reasoner", s.max_retries, Range::closed(0, 20));
    r.get_int(n, "max_concurrency", "reasoner", s.max_concurrency, Range::closed(1, 32));
    std::string bf;
    if (r.get_enum(n, "bbox_format", "reasoner", bf, {"pixels", "pixels_resized", "norm1000"}))
      s.bbox_format = *bbox_format_from_name(bf);
    std::string imf;
    if (r.get_enum(n, "image_format", "reasoner", imf, {"png", "jpeg"})) s.image_format = *image_format_from_name(imf);
    r.get_bool(n, "structured_output", "reasoner", s.structured_output);
    r.get_double(n, "temperature", "reasoner", s.temperature, Range::closed(0, 2));
    r.get_int(n, "max_tokens", "reasoner", s.max_tokens, Range::closed(16, 32768));
    r.get_double(n, "latency_s", "reasoner", s.latency_s, Range::closed(0, 60), "s");
    s.replay_file = path_of(n, "replay_file", "reasoner.replay_file", resolved);
    if (s.backend == ReasonerBackend::Replay) {
      if (s.replay_file.empty() && !n["replay_file"]) r.error(n, "reasoner.replay_file", "missing (required for backend replay): a transcript file");
      else if (resolved && !is_file(s.replay_file))
        r.error(n["replay_file"], "reasoner.replay_file", s.replay_file + " does not exist (a transcript recorded with dvlc run --record)");
    }
  }

  void bind_address(const YAML::Node& n, const std::string& path, std::string& out) {
    if (!r.get_string(n, "bind", path, out)) return;
    in_addr a{};
    if (::inet_pton(AF_INET, out.c_str(), &a) != 1)
      r.error(n["bind"], path + ".bind", "`" + out + "` is not an IPv4 address (0.0.0.0 for every interface, 127.0.0.1 for loopback)");
  }

  void sensors(const YAML::Node& n) {
    auto& s = c().sensors;
    s.lidar.driver = hardware() ? LidarDriver::Vlp16 : LidarDriver::Sim;
    s.odometry.source = hardware() ? OdometrySource::Udp : OdometrySource::Sim;
    if (!n) {
      if (hardware()) r.error(n, "sensors", "missing: hal: hardware needs sensors.lidar, sensors.cameras and sensors.odometry");
      return;
    }
    if (!r.expect_map(n, "sensors")) return;
    r.check_keys(n, "sensors", kSensorKeys);
    if (const YAML::Node l = n["lidar"]; l && r.expect_map(l, "sensors.lidar")) {
      r.check_keys(l, "sensors.lidar", kLidarKeys);
      std::string d;
      if (r.get_enum(l, "driver", "sensors.lidar", d, {"sim", "vlp16"})) {
        s.lidar.driver = d == "vlp16" ? LidarDriver::Vlp16 : LidarDriver::Sim;
        if (hardware() && s.lidar.driver == LidarDriver::Sim)
          r.error(l["driver"], "sensors.lidar.driver", "sim needs hal: sim; on hardware use vlp16");
        if (!hardware() && s.lidar.driver == LidarDriver::Vlp16)
          r.error(l["driver"], "sensors.lidar.driver",
                  "vlp16 needs hal: hardware; with hal: sim the sweeps come from dvlc-world (driver: sim), and the "
                  "simulated VLP-16 packet path is `dvlc run --lidar vlp16`");
      }
      bind_address(l, "sensors.lidar", s.lidar.bind);
      r.get_int(l, "port", "sensors.lidar", s.lidar.port, kPort);
      r.get_double(l, "min_range", "sensors.lidar", s.lidar.min_range, Range::closed(0, 10), "m");
      r.get_double(l, "max_range", "sensors.lidar", s.lidar.max_range, Range::open_closed(0.5, 130), "m");
      r.get_double(l, "mount_height", "sensors.lidar", s.lidar.mount_height, Range::closed(-2, 3), "m");
    }
    if (const YAML::Node cams = n["cameras"]) cameras(cams);
    else if (hardware()) r.error(n, "sensors.cameras", "missing: hal: hardware needs its cameras (device: /dev/videoN)");
    if (const YAML::Node o = n["odometry"]; o && r.expect_map(o, "sensors.odometry")) {
      r.check_keys(o, "sensors.odometry", kOdometryKeys);
      std::string src;
      if (r.get_enum(o, "source", "sensors.odometry", src, {"sim", "udp"})) {
        s.odometry.source = src == "udp" ? OdometrySource::Udp : OdometrySource::Sim;
        if (hardware() && s.odometry.source == OdometrySource::Sim)
          r.error(o["source"], "sensors.odometry.source", "sim needs hal: sim; on hardware use udp (the odometry process)");
        if (!hardware() && s.odometry.source == OdometrySource::Udp)
          r.error(o["source"], "sensors.odometry.source", "udp needs hal: hardware; with hal: sim the pose comes from dvlc-world (source: sim)");
      }
      bind_address(o, "sensors.odometry", s.odometry.bind);
      r.get_int(o, "port", "sensors.odometry", s.odometry.port, kPort);
      r.get_int(o, "staleness_ms", "sensors.odometry", s.odometry.staleness_ms, Range::closed(1, 5000));
      if (s.lidar.driver == LidarDriver::Vlp16 && s.odometry.source == OdometrySource::Udp &&
          s.lidar.port == s.odometry.port)
        r.error(o["port"] ? o["port"] : o, "sensors.odometry.port",
                std::to_string(s.odometry.port) + " is also sensors.lidar.port: each UDP input needs its own port");
    }
  }

  void cameras(const YAML::Node& cams) {
    if (!cams.IsSequence()) {
      r.error(cams, "sensors.cameras", "must be a list of cameras ({name, device, yaw_offset_deg, hfov_deg, width, height})");
      return;
    }
    if (static_cast<int>(cams.size()) > kMaxCameras)
      r.error(cams, "sensors.cameras", std::to_string(cams.size()) + " cameras: at most 4 (the panorama's limit)");
    for (size_t i = 0; i < cams.size(); ++i) {
      const YAML::Node n = cams[i];
      const std::string p = "sensors.cameras[" + std::to_string(i) + "]";
      if (!r.expect_map(n, p)) continue;
      r.check_keys(n, p, kCameraKeys);
      CameraSettings cam;
      r.get_string(n, "name", p, cam.name, true);
      for (const auto& other : c().sensors.cameras)
        if (!cam.name.empty() && other.name == cam.name) r.error(n["name"], p + ".name", "`" + cam.name + "` is used by another camera");
      if (r.get_string(n, "device", p, cam.device) && cam.device.rfind("/dev/", 0) != 0)
        r.error(n["device"], p + ".device", "`" + cam.device + "` is not a device path (/dev/video0)");
      if (r.get_string(n, "url", p, cam.url) && cam.url.find("://") == std::string::npos)
        r.error(n["url"], p + ".url", "`" + cam.url + "` is not a URL (rtsp://host/stream, http://...)");
      if (!cam.device.empty() && !cam.url.empty()) r.error(n["url"], p, "give device or url, not both");
      if (hardware() && cam.device.empty() && cam.url.empty())
        r.error(n, p, "hal: hardware needs `device: /dev/videoN` or `url: ...` for each camera");
      r.get_double(n, "yaw_offset_deg", p, cam.yaw_offset_deg, Range::closed(-180, 180), "deg");
      r.get_double(n, "hfov_deg", p, cam.hfov_deg, Range::open(10, 180), "deg");
      r.get_int(n, "width", p, cam.width, Range::closed(16, 4096));
      r.get_int(n, "height", p, cam.height, Range::closed(16, 4096));
      r.get_double(n, "mount_height", p, cam.mount_height, Range::closed(-2, 3), "m");
      c().sensors.cameras.push_back(cam);
    }
  }

  void limits(const YAML::Node& n) {
    auto& l = c().limits;
    const double team_max = member ? member->max_speed : 10.0;
    l.max_speed = team_max;
    if (!n) return;
    if (!r.expect_map(n, "limits")) return;
    r.check_keys(n, "limits", kLimitKeys);
    if (const YAML::Node g = n["geofence"]) {
      bool ok = g.IsSequence() && g.size() == 4;
      double v[4] = {0, 0, 0, 0};
      for (size_t i = 0; ok && i < 4; ++i) {
        try {
          v[i] = g[i].as<double>();
        } catch (const YAML::Exception&) {
          ok = false;
        }
      }
      if (!ok) {
        r.error(g, "limits.geofence", "expected [min_x, min_y, max_x, max_y] in metres");
      } else if (!(v[2] - v[0] >= 1 && v[3] - v[1] >= 1)) {
        r.error(g, "limits.geofence", "needs max_x >= min_x + 1 and max_y >= min_y + 1 (metres)");
      } else if (std::any_of(v, v + 4, [](double x) { return std::abs(x) > 1e4; })) {
        r.error(g, "limits.geofence", "coordinates must be in [-10000, 10000] m");
      } else {
        l.geofence = Geofence{v[0], v[1], v[2], v[3]};
      }
    }
    r.get_double(n, "max_speed", "limits", l.max_speed, Range::open_closed(0, team_max),
                 "m/s (up to the team file's max_speed for this robot)");
    r.get_double(n, "max_yaw_rate", "limits", l.max_yaw_rate, Range::open_closed(0, 6.3), "rad/s");
  }

  void agent_field(const YAML::Node& parent, const AgentField& f, const std::string& path) {
    double d = 0;
    int i = 0;
    bool b = false;
    const bool got = f.type == AgentFieldType::Double ? r.get_double(parent, f.name, path, d, f.range, f.unit)
                     : f.type == AgentFieldType::Int  ? (r.get_int(parent, f.name, path, i, f.range) && ((d = i), true))
                                                      : (r.get_bool(parent, f.name, path, b) && ((d = b), true));
    if (got) c().agent[f.path()] = d;
  }

  void agent(const YAML::Node& n) {
    if (!r.expect_map(n, "agent")) return;
    const auto groups = agent_groups();
    std::vector<std::string> valid = agent_field_names("");
    valid.insert(valid.end(), groups.begin(), groups.end());
    valid.push_back("policy");
    r.check_keys(n, "agent", valid);
    std::string pol;
    if (r.get_enum(n, "policy", "agent", pol, {"dvlc", "greedy"})) c().policy = pol == "greedy" ? Policy::Greedy : Policy::Dvlc;
    for (const auto& f : agent_fields())
      if (f.group.empty()) agent_field(n, f, "agent");
    for (const auto& g : groups) {
      const YAML::Node gn = n[g];
      if (!gn || !r.expect_map(gn, "agent." + g)) continue;
      r.check_keys(gn, "agent." + g, agent_field_names(g));
      for (const auto& f : agent_fields())
        if (f.group == g) agent_field(gn, f, "agent." + g);
    }
    // Cross-field checks on the values the agent will get.
    const AgentConfig a = to_agent_config(c(), res.team);
    auto at = [&](const std::string& g, const std::string& k) { return n[g] && n[g][k] ? n[g][k] : n; };
    if (!(a.candidates.g_min < a.candidates.g_max))
      r.error(at("candidates", "g_min"), "agent.candidates.g_min", "must be below candidates.g_max");
    if (!(a.mapper.min_z < a.mapper.max_z)) r.error(at("mapper", "min_z"), "agent.mapper.min_z", "must be below mapper.max_z");
    if (c().agent.count("grid.resolution") && c().agent.count("mapper.voxel") &&
        c().agent["grid.resolution"] != c().agent["mapper.voxel"])
      r.error(at("mapper", "voxel"), "agent.mapper.voxel", "must equal agent.grid.resolution (the mapper projects voxels 1:1 into cells)");
    if (c().agent.count("local.max_speed") && c().agent["local.max_speed"] > c().limits.max_speed)
      r.error(at("local", "max_speed"), "agent.local.max_speed", "exceeds limits.max_speed (" + std::to_string(c().limits.max_speed) + " m/s)");
  }
};

}  // namespace

hal::CameraInfo CameraSettings::info() const {
  hal::CameraInfo i;
  i.name = name;
  i.yaw_offset = yaw_offset_deg * M_PI / 180.0;
  i.hfov = hfov_deg * M_PI / 180.0;
  i.width = width;
  i.height = height;
  i.mount_height = mount_height;
  return i;
}

RobotConfigResult parse_robot_config(const std::string& text, const std::string& file, const RobotConfigOptions& opt) {
  RobotConfigResult res;
  res.config.file = file;
  ConfigReader r(file, res.errors, res.notes);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    r.error_at(e.mark.line + 1, "(yaml)", e.msg);
    return res;
  }
  if (!root.IsMap()) {
    r.error_at(1, "(top level)", "must be a mapping with at least `id` and `hal`");
    return res;
  }
  Parser p{r, res, opt, fs::absolute(fs::path(file)).parent_path()};
  p.top(root);
  return res;
}

RobotConfigResult load_robot_config(const std::string& path, const RobotConfigOptions& opt) {
  std::ifstream f(path);
  if (!f) {
    RobotConfigResult r;
    r.config.file = path;
    r.errors.push_back(path + ":0: (file): cannot open the robot configuration");
    return r;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_robot_config(ss.str(), path, opt);
}

}  // namespace dvlc::onboard
