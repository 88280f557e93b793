#pragma once
// Scores a mission against the scenario's hidden success criteria: every
// success object reported within 1.0 m of the truth, every success room
// entered and labelled (a room report from inside its polygon whose label
// matches its type), every required door opened, termination declared, all
// within the budget. Optional checks: every `picked` object picked up in the
// world (by the pick rule) and no other item of its class picked instead;
// every `report_time` clock reported (a report of it, as for objects, whose
// label carries a time "H:MM") within kTimeTolerance minutes of what it
// shows. On failure, names the paper's failure stage.
#include <optional>
#include <string>
#include <vector>

#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

constexpr double kFoundTolerance = 1.0;  // m
constexpr int kTimeTolerance = 5;        // minutes, a reported clock time

struct TargetReport {
  int robot = 0;
  double time_s = 0;
  std::string label;  // object class / description, or room type
  Vec2 position;
  bool is_room = false;
};

struct DoorReport {
  std::string door;
  int robot = 0;
  double time_s = 0;
};

struct PickReport {  // a world pick event
  std::string object;  // object name
  int robot = 0;
  double time_s = 0;
};

struct ScoredTarget {
  std::string target;
  int by = -1;
  Vec2 position;
  double time_s = 0;
};

struct MissionScore {
  bool success = false;
  std::optional<double> completion_time_s;
  std::vector<ScoredTarget> found, rooms, doors_opened, picked, times_reported;
  std::vector<std::string> missing;  // targets never met
  std::optional<std::string> failure_stage;
};

struct MissionEvidence {
  std::vector<TargetReport> reports;
  std::vector<DoorReport> doors;
  std::vector<PickReport> picks;
  std::optional<double> termination_s;
  bool door_help_attempted = false;  // an assistance or opening job ran
  bool team_out_of_targets = false;  // robots ran out of candidates at the end
};

MissionScore score_mission(const Scenario& sc, const MissionEvidence& ev);

// True when a report's label names the object (class, label, name or a
// synonym-free substring match), case-insensitive.
bool label_matches_object(const std::string& label, const Object& o);
bool label_matches_room(const std::string& label, const Room& r);
// The first "H:MM" time written in a text, as "3:40" (nullopt when none).
std::optional<std::string> time_in_text(const std::string& text);

}  // namespace dvlc::sim
