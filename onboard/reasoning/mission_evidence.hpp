#pragma once
// What the team's key_action_history says has been done, read with the
// synonym vocabulary of task_language. The agent writes statements like
//   "found clock at (3.1, 4.0)"            -> object found (position kept)
//   "found clock showing 3:40 at (3.1, 4.0)" -> found, and its time read
//   "found room Garage at (2.0, 3.0)"      -> room found
//   "opened door at (8.0, 6.7)"            -> a door opened
//   "picked up cup at (1.0, 2.0)"          -> an operation done on an object
//   "requested open_door at (8.0, 6.7)"    -> a request: nothing is done yet
//   "unable to pick up cup: no robot can"  -> an operation waived (infeasible)
// and other wordings are understood too ("the clock was found", "located a
// survivor", "entered the kitchen"). A negated statement ("no clock here",
// "did not find the garage") counts for nothing.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "hal/types.hpp"
#include "onboard/reasoning/contracts.hpp"
#include "onboard/reasoning/task_language.hpp"

namespace dvlc::onboard {

enum class StatementKind { None, Found, Opened, Operated, Requested, Infeasible };

struct StatementFacts {
  StatementKind kind = StatementKind::None;
  std::vector<Mention> mentions;      // what the statement is about
  std::string operation;              // Operated / Requested / Infeasible: pick_up, open_door, place
  std::optional<hal::Vec2> position;  // "(x, y)" when given
};
StatementFacts parse_statement(std::string_view statement);

struct MissionEvidence {
  std::map<std::string, int> objects_found;  // class -> number of statements
  std::set<std::string> rooms_found;         // room types
  int doors_opened = 0;
  std::set<std::pair<std::string, std::string>> operated;  // (operation, class)
  std::set<std::string> infeasible;                        // operations stated impossible
  std::map<std::string, std::string> readings;             // class -> time read ("found clock showing 3:40")
  bool object_found(const std::string& cls) const { return objects_found.count(cls) > 0; }
};
MissionEvidence read_evidence(const std::vector<HistoryEntry>& history);

// Whether one target of the instruction is accounted for by the evidence
// (a plural target: at least one found, or as many as it counts: "the 2
// victims"). Operations must be done or waived.
bool target_satisfied(const TaskTarget& t, const MissionEvidence& ev);

// The agent's my_current_observation says the exploration is over when it
// contains one of these phrases (case-insensitive): "no candidates left",
// "no candidates remain", "explored everything", "exploration complete",
// "exploration is complete", "fully explored", "nothing left to explore",
// "all areas explored".
bool exploration_complete(std::string_view observation);

}  // namespace dvlc::onboard
