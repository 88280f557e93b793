#pragma once
// A scripted reasoner for the agent-loop test: replies decided by the test
// for every prompt type, answered after a fixed sim-time latency, with a log
// of what was asked and answered. Boxes come from the image's reserved
// colours (image_analysis), the exploration pick from the mini-map's
// candidate squares: the script chooses the offered candidate nearest to the
// robot's point of interest and remembers where that candidate is.
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/mapping/grid_map.hpp"
#include "onboard/reasoning/reasoner.hpp"

namespace dvlc::test {

struct ScriptLogEntry {
  int robot = 0;
  onboard::PromptType type{};
  double asked_s = 0, delivered_s = -1;
  onboard::Json request_user;
  onboard::Json reply;
  bool manipulator_variant = false;
  std::optional<hal::Vec2> explore_pick;  // exploration: where the chosen candidate is
};

struct Script {
  onboard::GridSpec grid;                          // to read mini-map pixels back as metres
  std::map<int, hal::Vec2> interest;               // robot -> where it should explore towards
  std::vector<std::string> targets;                // classes the verification reports
  std::set<int> detectors;                         // robots whose verification may report them
  int door_operator = 2;                           // the blocked-door reply's operation_robot_id
  int hold_termination_once = 1;                   // "not yet" replies despite full evidence
  std::vector<ScriptLogEntry> log;

  onboard::Json answer(int robot, const onboard::ReasonerRequest& r, double now_s, ScriptLogEntry& e);
  // Every target's "found <class>" line is in the history of the request.
  bool all_targets_in(const onboard::Json& history) const;
};

class ScriptedReasoner final : public onboard::Reasoner {
 public:
  static constexpr double kLatencyS = 0.5;
  ScriptedReasoner(Script& script, const hal::Clock& clock, int robot) : script_(script), clock_(clock), robot_(robot) {}
  onboard::Ticket submit(onboard::ReasonerRequest request) override;
  std::optional<onboard::ReasonerReply> poll(onboard::Ticket ticket) override;
  void cancel(onboard::Ticket ticket) override { pending_.erase(ticket); }
  const onboard::ReasonerStats& stats() const override { return stats_; }
  std::string name() const override { return "scripted"; }
  // The exploration pick delivered last (what the next explore decision must be).
  const std::optional<hal::Vec2>& last_delivered_pick() const { return last_pick_; }

 private:
  struct Pending {
    hal::Time ready;
    size_t log_index;
    onboard::ReasonerReply reply;
  };
  Script& script_;
  const hal::Clock& clock_;
  int robot_;
  onboard::Ticket next_ = 1;
  std::map<onboard::Ticket, Pending> pending_;
  std::optional<hal::Vec2> last_pick_;
  onboard::ReasonerStats stats_;
};

}  // namespace dvlc::test
