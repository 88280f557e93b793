#pragma once
// A small team for daemon lifecycle tests: a scenario and a team file written
// by the test (one mobile manipulator, its own leader, in two rooms), the
// plan `dvlc launch` would make for it, and the processes (dvlc-world with a
// drive trace, one dvlcd per robot) started by the test itself.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "tools/dvlc/launch_plan.hpp"
#include "tools/dvlc/process_group.hpp"

namespace dvlc::test {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

inline std::string slurp(const std::string& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline bool wait_until(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(100ms);
  }
  return pred();
}

inline long long now_wall_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

// The world's drive trace (tools/dvlc-world/drive_trace.hpp), one JSON per line.
inline std::vector<nlohmann::json> read_trace(const std::string& file) {
  std::vector<nlohmann::json> out;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line.back() != '}') continue;  // a line being written
    try {
      out.push_back(nlohmann::json::parse(line));
    } catch (const std::exception&) {
    }
  }
  return out;
}

struct SmallTeamOptions {
  std::string name;
  int team_domain = 50, sim_domain = 51;
  bool with_drone = false;          // a drone (the leader) besides the manipulator
  std::string instruction = "Find the clock.";
  double speed = 2.0;               // 0 = as fast as the daemons go
  double budget_s = 900;
  bool drive_trace = true;
  bool world_progress = false;      // the world's progress line (sim time) on its log
  std::string scenario_text;        // "" = the two-room scenario below (its robots must be in the team)
};

struct SmallTeam {
  explicit SmallTeam(const SmallTeamOptions& so) {
    dir = (fs::temp_directory_path() / fmt::format("dvlc_{}_{}", so.name, getpid())).string();
    fs::remove_all(dir);
    fs::create_directories(dir + "/config");
    // prompts_dir is next to the team file's folder in generated robot YAMLs.
    fs::create_directory_symlink(fs::absolute(DVLC_SOURCE_DIR "/prompts"), dir + "/prompts");
    std::ofstream(dir + "/config/team.yaml") << team_yaml(so.with_drone);
    std::ofstream(dir + "/scenario.yaml")
        << (so.scenario_text.empty() ? scenario_yaml(so.with_drone, so.instruction, so.budget_s) : so.scenario_text);
    tools::LaunchOptions o;
    o.scenario = dir + "/scenario.yaml";
    o.out_dir = dir + "/run";
    o.team_file = dir + "/config/team.yaml";
    o.cyclonedds = fs::absolute(DVLC_SOURCE_DIR "/config/cyclonedds.xml").string();
    o.bin_dir = DVLC_BIN_DIR;
    o.speed = so.speed;
    o.budget_s = so.budget_s;
    o.team_domain = so.team_domain;
    o.sim_domain = so.sim_domain;
    o.reasoning_latency_s = 0.2;
    opt = o;
    plan = tools::make_launch_plan(o);
    if (so.drive_trace) {
      trace = dir + "/drives.jsonl";
      plan.world_argv.push_back("--drive-trace");
      plan.world_argv.push_back(trace);
    }
    if (so.world_progress) std::erase(plan.world_argv, std::string("--no-progress"));
  }
  ~SmallTeam() {
    procs.stop_all(5s);
    if (!::testing::Test::HasFailure()) fs::remove_all(dir);
  }

  bool start_world(std::string* err) {
    world = procs.spawn("world", plan.world_argv, plan.world_log, err);
    return world > 0;
  }
  pid_t start_robot(const tools::LaunchPlan::Robot& r, const std::string& log, std::string* err) {
    const pid_t p = procs.spawn(r.name, r.argv, log, err);
    if (p > 0) daemons[r.id] = p;
    return p;
  }
  bool world_running() { return slurp(plan.world_log).find("dvlc-world: running") != std::string::npos; }
  const tools::LaunchPlan::Robot& robot(const std::string& prefix) const {
    for (const auto& r : plan.robots)
      if (r.name.rfind(prefix, 0) == 0) return r;
    throw std::runtime_error("no robot " + prefix);
  }
  std::string state_dir(const tools::LaunchPlan::Robot& r) const { return opt.out_dir + "/state/" + r.name; }

  static std::string team_yaml(bool with_drone) {
    std::string y = fmt::format("leader: {}\nrobots:\n", with_drone ? 0 : 2);
    if (with_drone)
      y += "  - {id: 0, robot_type: drone, description: \"Quadcopter drone with four cameras and a LiDAR; no arm.\", "
           "function: [search, fly], max_speed: 2.0, max_accel: 2.0, radius: 0.3, altitude: 1.5}\n";
    y += "  - {id: 2, robot_type: mobile_manipulator, description: \"Wheeled mobile manipulator with four cameras, a "
         "LiDAR and a six-joint arm with a gripper; can open doors and pick things up.\", function: [search, navigate, "
         "open_door, pick_up, place], max_speed: 0.8, max_accel: 1.0, radius: 0.35, altitude: 0.0}\n";
    return y;
  }
  // Three rooms in a row joined by open doors; the target is in the far one.
  static std::string scenario_yaml(bool with_drone, const std::string& instruction, double budget_s) {
    std::string y =
        "name: lifecycle_flat\nsize: [15.0, 6.0]\n"
        "walls:\n  - [[0,0],[15,0],[15,6],[0,6],[0,0]]\n  - [[5,0],[5,2.5]]\n  - [[5,3.5],[5,6]]\n"
        "  - [[10,0],[10,3.5]]\n  - [[10,4.5],[10,6]]\n"
        "doors:\n  - {id: first_door, segment: [[5,2.5],[5,3.5]], state: open}\n"
        "  - {id: second_door, segment: [[10,3.5],[10,4.5]], state: open}\n"
        "rooms:\n  - {name: kitchen, type: Kitchen, polygon: [[0,0],[5,0],[5,6],[0,6]]}\n"
        "  - {name: living_room, type: Living Room, polygon: [[5,0],[10,0],[10,6],[5,6]]}\n"
        "  - {name: office, type: Office, polygon: [[10,0],[15,0],[15,6],[10,6]]}\n"
        "objects:\n  - {name: table, class: table, position: [2.0, 4.5], size: [1.2, 0.7], height: 0.75}\n"
        "  - {name: sofa, class: sofa, position: [7.5, 1.0], size: [2.0, 0.9], height: 0.9}\n"
        "  - {name: clock, class: clock, position: [14.85, 1.0], size: [0.1, 0.4], height: 1.8}\n"
        "robots:\n";
    if (with_drone) y += "  - {id: 0, start: [1.5, 1.0, 0.0]}\n";
    y += "  - {id: 2, start: [1.0, 1.5, 0.0]}\n";
    y += fmt::format("mission:\n  instruction: \"{}\"\n  success:\n    objects: [clock]\n  budget_s: {}\n", instruction,
                     budget_s);
    return y;
  }

  std::string dir, trace;
  tools::LaunchOptions opt;
  tools::LaunchPlan plan;
  tools::ProcessGroup procs;
  pid_t world = -1;
  std::map<int, pid_t> daemons;
};

}  // namespace dvlc::test
