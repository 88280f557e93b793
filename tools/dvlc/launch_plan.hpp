#pragma once
// What `dvlc launch` starts, written down before it starts anything: one
// robot YAML per scenario robot (hal: sim; the manipulator's base and arm on
// a UDP CAN bus of its own), and the command lines of dvlc-world and of each
// dvlcd. Tests use the same plan to start (and kill) the processes themselves.
#include <string>
#include <vector>

#include "sim_hal/world/scenario.hpp"

namespace dvlc::tools {

struct LaunchOptions {
  std::string scenario;
  std::string out_dir;
  uint64_t seed = 1;
  double speed = 4.0;
  double budget_s = 0;          // 0 = the scenario's
  int team_domain = 0;
  int sim_domain = 1;
  std::string cyclonedds;       // "" = config/cyclonedds.xml
  std::string team_file;        // "" = config/team.yaml
  std::string bin_dir;          // "" = next to this executable
  std::vector<std::string> robot_configs;  // given YAMLs instead of generated ones
  int can_group = 0;            // 239.0.<group>.<robot id>; 0 = from the team domain
  double reasoning_latency_s = 0.5;
  double world_ack_timeout_s = 3.0;  // dvlc-world --ack-timeout (world_server.hpp)
  bool no_can = false;          // the manipulator's base and arm over the simulator link (no UDP CAN bus)
};

struct LaunchPlan {
  struct Robot {
    int id = 0;
    std::string name, config, log;
    std::vector<std::string> argv;
  };
  sim::Scenario scenario;
  std::string instruction;
  int leader = 0;
  std::vector<std::string> world_argv;
  std::string world_log;
  std::vector<Robot> robots;
  std::string cyclonedds;
};

// Writes DIR/robots/*.yaml (unless given) and fills the command lines;
// throws std::runtime_error with what is wrong.
LaunchPlan make_launch_plan(const LaunchOptions& opt);
// The folder of the running executable (for dvlc-world and dvlcd).
std::string executable_dir();

}  // namespace dvlc::tools
