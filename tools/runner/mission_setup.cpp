#include "tools/runner/mission_setup.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "sim_hal/world/scenario_loader.hpp"

namespace dvlc::tools {

using nlohmann::json;

sim::Scenario load_mission_scenario(const std::string& name) {
  auto path = sim::resolve_scenario(name);
  if (!path) throw std::runtime_error("scenario '" + name + "' not found (a file, or a name in config/scenarios/)");
  auto r = sim::load_scenario_file(*path);
  if (!r.ok()) {
    std::string msg = "scenario " + *path + " is invalid:";
    for (const auto& e : r.errors) msg += "\n  " + e.file + ":" + std::to_string(e.line) + ": " + e.field + ": " + e.message;
    throw std::runtime_error(msg);
  }
  return r.scenario;
}

onboard::TeamConfig load_mission_team(const std::string& file) {
  const std::string f = file.empty() ? onboard::default_team_file() : file;
  auto tr = onboard::load_team_config(f);
  if (!tr.ok()) {
    std::string msg = "team file is invalid:";
    for (const auto& e : tr.errors) msg += "\n  " + e;
    throw std::runtime_error(msg);
  }
  return tr.team;
}

sim::SimRobotConfig mission_robot_config(const onboard::TeamMember& me, int id) {
  const bool drone = me.description.robot_type == "drone";
  auto scfg = sim::SimRobotConfig::for_type(id, drone ? sim::BodyType::Drone : sim::BodyType::MobileManipulator);
  // The mission's LiDAR: 16 rings at a 0.4 degree step, 4 sweeps a second
  // (the agent maps every sweep; a 0.1 m grid needs no finer step).
  scfg.lidar.columns = 900;
  scfg.lidar_rate_hz = 4.0;
  scfg.lidar.dropout_rate = 0.01;
  if (drone) {
    scfg.drone.max_speed = me.max_speed;
    scfg.drone.max_accel = me.max_accel;
    scfg.drone.radius = me.radius;
    scfg.drone.start_altitude = me.altitude;
  } else {
    scfg.base.max_speed = me.max_speed;
    scfg.base.radius = me.radius;
  }
  return scfg;
}

void MissionTimeline::record(const onboard::AgentEvent& e) {
  using onboard::AgentEventKind;
  const double t = hal::to_seconds(e.time);
  if (e.kind == AgentEventKind::Mode) return;
  events.push_back({{"t", std::round(t * 10) / 10}, {"robot", e.robot}, {"event", onboard::to_string(e.kind)},
                    {"detail", e.detail}, {"position", {std::round(e.position.x * 100) / 100, std::round(e.position.y * 100) / 100}}});
  if (e.kind == AgentEventKind::Discovery) evidence.reports.push_back({e.robot, t, e.detail, e.position, e.is_room});
  if (e.kind == AgentEventKind::Termination && !evidence.termination_s) evidence.termination_s = t;
  if (e.kind == AgentEventKind::AssistAccept || e.kind == AgentEventKind::DoorOpened) door_jobs = true;
}

json event_to_json(const onboard::AgentEvent& e) {
  return {{"kind", onboard::to_string(e.kind)}, {"robot", e.robot}, {"t_ns", e.time.count()}, {"detail", e.detail},
          {"x", e.position.x}, {"y", e.position.y}, {"room", e.is_room}};
}

std::optional<onboard::AgentEvent> event_from_json(const json& j) {
  try {
    onboard::AgentEvent e;
    const std::string kind = j.at("kind").get<std::string>();
    bool found = false;
    for (int k = 0; k < 64 && !found; ++k) {
      const char* name = onboard::to_string(static_cast<onboard::AgentEventKind>(k));
      if (!name || std::strcmp(name, "?") == 0) break;
      if (kind == name) {
        e.kind = static_cast<onboard::AgentEventKind>(k);
        found = true;
      }
    }
    if (!found) return std::nullopt;
    e.robot = j.at("robot").get<int>();
    e.time = hal::Time(j.at("t_ns").get<int64_t>());
    e.detail = j.value("detail", "");
    e.position = {j.value("x", 0.0), j.value("y", 0.0)};
    e.is_room = j.value("room", false);
    return e;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

void RobotTally::set_vlm(const onboard::ReasonerStats& s) {
  vlm_calls = s.calls;
  vlm_fallbacks = s.fallbacks;
  vlm_invalid = s.invalid_replies;
  vlm_prompt_tokens = s.prompt_tokens;
  vlm_completion_tokens = s.completion_tokens;
  vlm_retries = s.retries;
  reasoning_s = s.latency_total_s;
}

json vlm_status_json(const onboard::ReasonerStats& s) {
  return {{"vlm_calls", s.calls},
          {"vlm_fallbacks", s.fallbacks},
          {"vlm_invalid", s.invalid_replies},
          {"vlm_prompt_tokens", s.prompt_tokens},
          {"vlm_completion_tokens", s.completion_tokens},
          {"vlm_retries", s.retries},
          {"reasoning_s", s.latency_total_s}};
}

void read_vlm_status(const json& status, RobotTally& t) {
  t.vlm_calls = status.value("vlm_calls", uint64_t{0});
  t.vlm_fallbacks = status.value("vlm_fallbacks", uint64_t{0});
  t.vlm_invalid = status.value("vlm_invalid", uint64_t{0});
  t.vlm_prompt_tokens = status.value("vlm_prompt_tokens", uint64_t{0});
  t.vlm_completion_tokens = status.value("vlm_completion_tokens", uint64_t{0});
  t.vlm_retries = status.value("vlm_retries", uint64_t{0});
  t.reasoning_s = status.value("reasoning_s", 0.0);
}

json mission_report(const MissionReportInput& in) {
  const sim::Scenario& sc = *in.scenario;
  const auto& score = in.score;
  json r;
  r["scenario"] = sc.name;
  r["scenario_file"] = sc.file;
  r["seed"] = in.seed;
  r["policy"] = in.policy;
  r["reasoner"] = in.reasoner;
  r["instruction"] = sc.mission.instruction;
  r["success"] = score.success;
  r["completion_time_s"] = score.completion_time_s
                               ? json(std::round((*score.completion_time_s - in.mission_start_s) * 10) / 10)
                               : json();
  if (in.mission_start_s > 0) r["mission_start_s"] = std::round(in.mission_start_s * 10) / 10;
  r["budget_s"] = in.budget_s;
  json steps = json::object(), bytes = json::object(), calls = json::object(), reasoning = json::object();
  json fallbacks = json::object(), invalid = json::object();
  json prompt_tokens = json::object(), completion_tokens = json::object(), retries = json::object();
  int total = 0;
  std::vector<double> cycle;
  for (const auto& m : in.robots) {
    const std::string id = std::to_string(m.id);
    steps[id] = m.steps;
    total += m.steps;
    bytes[id] = m.bytes_sent;
    calls[id] = m.vlm_calls;
    fallbacks[id] = m.vlm_fallbacks;
    invalid[id] = m.vlm_invalid;
    prompt_tokens[id] = m.vlm_prompt_tokens;
    completion_tokens[id] = m.vlm_completion_tokens;
    retries[id] = m.vlm_retries;
    reasoning[id] = std::round(m.reasoning_s * 10) / 10;
    cycle.insert(cycle.end(), m.cycle_ms.begin(), m.cycle_ms.end());
  }
  r["steps"] = steps;
  r["total_steps"] = total;
  auto targets = [](const std::vector<sim::ScoredTarget>& v, const char* key, bool pos) {
    json a = json::array();
    for (const auto& t : v) {
      json o = {{key, t.target}, {"by", t.by}, {"time_s", std::round(t.time_s * 10) / 10}};
      if (pos) o["position"] = {std::round(t.position.x * 100) / 100, std::round(t.position.y * 100) / 100};
      a.push_back(o);
    }
    return a;
  };
  r["found"] = targets(score.found, "target", true);
  r["rooms"] = targets(score.rooms, "target", false);
  r["doors_opened"] = targets(score.doors_opened, "door", false);
  r["missing"] = score.missing;
  r["failure_stage"] = score.failure_stage ? json(*score.failure_stage) : json();
  r["bytes_sent"] = bytes;
  r["vlm_calls"] = calls;
  r["vlm_fallbacks"] = fallbacks;        // replies replaced by the built-in reasoner's
  r["vlm_invalid_replies"] = invalid;    // replies that failed validation (before retry)
  r["vlm_prompt_tokens"] = prompt_tokens;          // usage of every reply (the transcript's, summed)
  r["vlm_completion_tokens"] = completion_tokens;
  r["vlm_retries"] = retries;                      // transport retries (timeouts, 429, 5xx)
  r["reasoning_time_s"] = reasoning;
  std::sort(cycle.begin(), cycle.end());
  auto pct = [&](double q) { return cycle.empty() ? 0.0 : cycle[std::min(cycle.size() - 1, static_cast<size_t>(q * cycle.size()))]; };
  r["decision_cycle_ms"] = {{"p50", std::round(pct(0.5) * 100) / 100}, {"p99", std::round(pct(0.99) * 100) / 100},
                            {"samples", cycle.size()}};
  r["sim_time_s"] = std::round(in.sim_time_s * 10) / 10;
  r["wall_time_s"] = std::round(in.wall_time_s * 100) / 100;
  r["speedup"] = std::round(in.sim_time_s / std::max(1e-9, in.wall_time_s) * 10) / 10;
  r["collisions"] = in.collisions;
  r["timeline"] = in.timeline;
  return r;
}

}  // namespace dvlc::tools
