#include "onboard/daemon/team_config.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "onboard/team/auth_envelope.hpp"

namespace dvlc::onboard {

namespace {
struct Ctx {
  std::string file;
  std::vector<std::string>* errors;
  void error(const YAML::Node& n, const std::string& field, const std::string& msg) const {
    const int line = n.IsDefined() ? n.Mark().line + 1 : 0;
    errors->push_back(file + ":" + std::to_string(line) + ": " + field + ": " + msg);
  }
};

template <class T>
bool read(const Ctx& c, const YAML::Node& parent, const std::string& key, const std::string& path, T& out,
          bool required) {
  const YAML::Node n = parent[key];
  if (!n) {
    if (required) c.error(parent, path + key, "missing (required)");
    return false;
  }
  try {
    out = n.as<T>();
    return true;
  } catch (const YAML::Exception&) {
    c.error(n, path + key, "wrong type");
    return false;
  }
}

const std::set<std::string> kRobotKeys{"id", "robot_type", "description", "function", "max_speed",
                                       "max_accel", "radius", "altitude"};
const std::set<std::string> kFunctions{"search", "fly", "navigate", "open_door", "pick_up", "place"};
}  // namespace

std::vector<RobotDescription> TeamConfig::descriptions() const {
  std::vector<RobotDescription> out;
  for (const auto& r : robots) out.push_back(r.description);
  return out;
}

const TeamMember* TeamConfig::find(int id) const {
  for (const auto& r : robots)
    if (r.description.id == id) return &r;
  return nullptr;
}

TeamConfigResult parse_team_config(const std::string& text, const std::string& file) {
  TeamConfigResult res;
  res.team.file = file;
  Ctx c{file, &res.errors};
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    res.errors.push_back(file + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    return res;
  }
  if (!root.IsMap()) {
    res.errors.push_back(file + ":1: top level must be a map with `leader` and `robots`");
    return res;
  }
  for (const auto& kv : root) {
    const auto k = kv.first.as<std::string>();
    if (k != "leader" && k != "robots" && k != "fleet_key_file")
      c.error(kv.first, k, "unknown key (valid: leader, robots, fleet_key_file)");
  }
  read(c, root, "leader", "", res.team.leader, false);
  // Optional: team messages authenticated with this key (relative to the file's folder).
  if (read(c, root, "fleet_key_file", "", res.team.fleet_key_file, false) && !res.team.fleet_key_file.empty()) {
    std::filesystem::path p(res.team.fleet_key_file);
    if (p.is_relative()) p = std::filesystem::path(file).parent_path() / p;
    res.team.fleet_key_file = p.lexically_normal().string();
    if (auto k = read_fleet_key(res.team.fleet_key_file); !k.ok()) c.error(root["fleet_key_file"], "fleet_key_file", k.error);
  }
  const YAML::Node robots = root["robots"];
  if (!robots || !robots.IsSequence()) {
    c.error(root, "robots", "missing or not a list");
    return res;
  }
  std::set<int> ids;
  for (size_t i = 0; i < robots.size(); ++i) {
    const YAML::Node r = robots[i];
    const std::string path = "robots[" + std::to_string(i) + "].";
    if (!r.IsMap()) {
      c.error(r, path, "must be a map");
      continue;
    }
    for (const auto& kv : r) {
      const auto k = kv.first.as<std::string>();
      if (!kRobotKeys.count(k)) c.error(kv.first, path + k, "unknown key");
    }
    TeamMember m;
    read(c, r, "id", path, m.description.id, true);
    read(c, r, "robot_type", path, m.description.robot_type, true);
    read(c, r, "description", path, m.description.description, true);
    read(c, r, "function", path, m.description.function, true);
    read(c, r, "max_speed", path, m.max_speed, false);
    read(c, r, "max_accel", path, m.max_accel, false);
    read(c, r, "radius", path, m.radius, false);
    read(c, r, "altitude", path, m.altitude, false);
    if (m.description.robot_type != "drone" && m.description.robot_type != "mobile_manipulator")
      c.error(r["robot_type"], path + "robot_type", "must be drone or mobile_manipulator");
    for (const auto& f : m.description.function)
      if (!kFunctions.count(f))
        c.error(r["function"], path + "function", "unknown function '" + f +
                                                     "' (valid: search, fly, navigate, open_door, pick_up, place)");
    if (!(m.max_speed > 0 && m.max_speed <= 10)) c.error(r["max_speed"], path + "max_speed", "must be in (0, 10] m/s");
    if (!(m.radius > 0.05 && m.radius < 2)) c.error(r["radius"], path + "radius", "must be in (0.05, 2) m");
    if (!ids.insert(m.description.id).second) c.error(r["id"], path + "id", "duplicate robot id");
    res.team.robots.push_back(m);
  }
  if (!ids.count(res.team.leader)) c.error(root["leader"], "leader", "is not the id of a robot in `robots`");
  return res;
}

TeamConfigResult load_team_config(const std::string& path) {
  std::ifstream f(path);
  if (!f) {
    TeamConfigResult r;
    r.errors.push_back(path + ":0: cannot open the team file");
    return r;
  }
  std::stringstream ss;
  ss << f.rdbuf();
  return parse_team_config(ss.str(), path);
}

std::string default_team_file() {
  namespace fs = std::filesystem;
  for (const char* p : {"config/team.yaml", "../config/team.yaml", "/etc/dvlc/team.yaml"})
    if (fs::exists(p)) return p;
  std::error_code ec;
  const auto exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (auto cand : {exe.parent_path() / "../share/dvlc/config/team.yaml", exe.parent_path() / "../../config/team.yaml"})
      if (fs::exists(cand)) return cand.lexically_normal().string();
  }
  return "config/team.yaml";
}

}  // namespace dvlc::onboard
