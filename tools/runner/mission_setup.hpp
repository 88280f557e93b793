#pragma once
// The pieces of a mission that the in-process runner (mission_runner.cpp)
// and the world server (dvlc-world run) share: loading the scenario and the
// team, the simulated robot of a team member, the evidence the scorer needs
// from the agents' events, and the report of DESIGN.md.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "onboard/agent/agent_events.hpp"
#include "onboard/daemon/team_config.hpp"
#include "onboard/reasoning/reasoner.hpp"
#include "sim_hal/sim_robot.hpp"
#include "sim_hal/world/mission_scorer.hpp"
#include "sim_hal/world/scenario.hpp"

namespace dvlc::tools {

// Throw std::runtime_error with every file:line error.
sim::Scenario load_mission_scenario(const std::string& name_or_file);
onboard::TeamConfig load_mission_team(const std::string& file);  // "" = the default team file

// The mission's simulated robot for a team member (LiDAR 4 Hz, 0.4 degrees).
sim::SimRobotConfig mission_robot_config(const onboard::TeamMember& me, int id);

// Agent events -> the scorer's evidence and the report's timeline.
struct MissionTimeline {
  nlohmann::json events = nlohmann::json::array();
  sim::MissionEvidence evidence;
  bool door_jobs = false;
  void record(const onboard::AgentEvent& e);
};
// An agent event as JSON (the daemons send them to the world) and back.
nlohmann::json event_to_json(const onboard::AgentEvent& e);
std::optional<onboard::AgentEvent> event_from_json(const nlohmann::json& j);

// What one robot contributes to the report.
struct RobotTally {
  int id = 0;
  int steps = 0;
  uint64_t bytes_sent = 0;
  uint64_t vlm_calls = 0, vlm_fallbacks = 0, vlm_invalid = 0;
  uint64_t vlm_prompt_tokens = 0, vlm_completion_tokens = 0, vlm_retries = 0;
  double reasoning_s = 0;
  std::vector<double> cycle_ms;
  void set_vlm(const onboard::ReasonerStats& s);
};

// A robot's VLM figures in its status JSON (dvlcd to the world: vlm_calls,
// vlm_fallbacks, vlm_invalid, vlm_prompt_tokens, vlm_completion_tokens,
// vlm_retries, reasoning_s) and back into its tally.
nlohmann::json vlm_status_json(const onboard::ReasonerStats& s);
void read_vlm_status(const nlohmann::json& status, RobotTally& t);

struct MissionReportInput {
  const sim::Scenario* scenario = nullptr;
  uint64_t seed = 1;
  std::string policy = "dvlc", reasoner = "builtin";
  double budget_s = 0;
  sim::MissionScore score;
  std::vector<RobotTally> robots;
  double sim_time_s = 0, wall_time_s = 0;
  // Sim time at which the team took up the mission. The in-process runner
  // gives it at 0; separate daemons get it from `dvlc mission` a few seconds
  // after the world starts, and completion time counts from then.
  double mission_start_s = 0;
  uint64_t collisions = 0;
  nlohmann::json timeline = nlohmann::json::array();
};

// report.json (DESIGN.md fields and the runner's extras).
nlohmann::json mission_report(const MissionReportInput& in);

}  // namespace dvlc::tools
