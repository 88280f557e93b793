// Task decomposition at the start (paper, Task Decomposition): the leader
// proposes subtasks, every follower reviews them against its body, rounds
// until all accept or the round limit is reached; the accepted set is
// broadcast once and stored with the original instruction.
#include <sstream>

#include "onboard/agent/agent.hpp"
#include "onboard/reasoning/reply_validator.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kReviewWaitS = 20.0;

std::vector<std::string> split_subtasks(const std::string& s) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, ',')) {
    while (!cur.empty() && cur.front() == ' ') cur.erase(cur.begin());
    if (!cur.empty()) out.push_back(cur);
  }
  return out;
}
}  // namespace

void Agent::allocation_tick() {
  const double t = now_s();
  const bool leader = cfg_.self.id == cfg_.leader;
  if (!leader) {
    if (t - allocation_started_s_ > cfg_.allocation_timeout_s) {
      history_.add(cfg_.self.id, "started without an accepted task plan");
      phase_ = Phase::Running;
      set_mode(Mode::Explore);
    }
    return;
  }
  if (in_flight("propose")) return;
  if (allocation_round_ == 0) {
    allocation_round_ = 1;
    AllocationRequest req{cfg_.self.id, mission_, cfg_.team, allocation_chat_};
    submit(make_leader_request(req), Pending{PromptType::LeaderDecomposition, "propose"});
    return;
  }
  // Waiting for reviews of the current round.
  size_t expected = 0, got = 0;
  bool all_ok = true;
  for (const auto& [id, m] : team_) {
    if (m.lost) continue;
    ++expected;
    auto it = reviews_.find(id);
    if (it != reviews_.end()) {
      ++got;
      all_ok = all_ok && it->second;
    }
  }
  const bool timed_out = t - allocation_started_s_ > kReviewWaitS * allocation_round_;
  if (got < expected && !timed_out) return;
  if ((all_ok || allocation_round_ >= cfg_.max_allocation_rounds || timed_out) && !task_assign_.empty()) {
    link_.publish(AllocationAccepted{task_assign_, split_subtasks(task_assign_)});
    history_.add(cfg_.self.id, "task plan accepted: " + task_assign_);
    phase_ = Phase::Running;
    set_mode(Mode::Explore);
    return;
  }
  ++allocation_round_;
  reviews_.clear();
  AllocationRequest req{cfg_.self.id, mission_, cfg_.team, allocation_chat_};
  submit(make_leader_request(req), Pending{PromptType::LeaderDecomposition, "propose"});
}

void Agent::on_allocation_reply(const Pending& p, const Json& reply) {
  if (p.purpose == "propose") {
    auto r = parse_leader(reply);
    task_assign_ = r.ok() ? r.value->task_assign : ("find what the task asks: " + mission_);
    allocation_chat_.push_back("leader " + std::to_string(cfg_.self.id) + ": " + task_assign_);
    reviews_.clear();
    link_.publish(AllocationProposal{allocation_round_, task_assign_});
    return;
  }
  auto r = parse_follower(reply);
  const bool done = r.ok() ? r.value->task_done : true;
  const std::string fb = r.ok() ? r.value->feedback : "";
  link_.publish(AllocationReview{allocation_round_, done, fb});
}

}  // namespace dvlc::onboard
