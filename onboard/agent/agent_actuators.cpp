// Actuator faults (issue 9): a manipulator whose CAN bus goes bus-off or
// whose drive faults mid-motion stops everything at once (quick stop of base
// and arm), gives up its job (the requester gets a failed AssistDone and asks
// again, so another capable robot may take it), tells the team (a task
// statement, and "fault" as its mode in every state message, so teammates
// stop choosing it for door and pick jobs) and commands nothing more while
// the fault lasts (ActuatorHealth probes for recovery). When the actuators
// are usable again it says so and rejoins the mission as an explorer.
#include <cstdio>

#include "onboard/agent/agent.hpp"
#include "onboard/agent/assist_job.hpp"

namespace dvlc::onboard {

void Agent::actuators_tick() {
  switch (actuator_health_.update(now_s())) {
    case ActuatorHealth::Event::Faulted: return on_actuator_fault();
    case ActuatorHealth::Event::Recovered: return on_actuator_recovery();
    case ActuatorHealth::Event::None: return;
  }
}

bool Agent::teammate_can_assist(int id) const {
  const auto it = team_.find(id);
  return it != team_.end() && !it->second.lost && it->second.mode != kFaultMode;
}

void Agent::on_actuator_fault() {
  halt();  // quick stop of the base and the arm
  const std::string why = actuator_health_.reason();
  trace(cfg_.self.id, now_s(), "actuator fault: %s", why.c_str());
  std::string gave_up;
  if (job_) {
    char buf[96];
    std::snprintf(buf, sizeof buf, "; gave up the %s job of robot %d", job_->kind == AssistJob::Kind::Pick ? "pick" : "door",
                  job_->requester);
    gave_up = buf;
    job_->actuator_fault = true;  // no stow command: nothing more reaches the drives
    finish_job(false);            // the requester hears a failed AssistDone and asks again
  }
  if (goal_) {
    goal_.reset();
    link_.publish(GoalMsg{false, {}});
  }
  const std::string statement = "actuator fault: " + why + gave_up + "; takes no door or pick jobs until it clears";
  history_.add(cfg_.self.id, statement);
  link_.publish(DiscoveryMsg{statement, "", false, {pose_.x, pose_.y}});
  emit(AgentEventKind::ActuatorFault, statement, {pose_.x, pose_.y});
  set_mode(Mode::Idle);
  // Say it now rather than at the next state period.
  RobotStateMsg s;
  s.pose = pose_;
  s.mode = kFaultMode;
  s.steps = steps_;
  link_.publish(s);
}

void Agent::on_actuator_recovery() {
  const std::string statement = "actuators recovered: takes door and pick jobs again";
  trace(cfg_.self.id, now_s(), "%s", statement.c_str());
  history_.add(cfg_.self.id, statement);
  link_.publish(DiscoveryMsg{statement, "", false, {pose_.x, pose_.y}});
  emit(AgentEventKind::ActuatorRecovered, statement, {pose_.x, pose_.y});
  motion_.stop();  // from a clean state: the next decision plans afresh
  if (phase_ == Phase::Running) set_mode(Mode::Explore);
  last_state_s_ = -1e9;  // the next tick's state message says it is back
}

}  // namespace dvlc::onboard
