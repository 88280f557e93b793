#include "tools/runner/fault_session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "onboard/reasoning/builtin_reasoner.hpp"
#include "onboard/reasoning/validating_reasoner.hpp"
#include "tools/runner/black_camera.hpp"
#include "tools/runner/dropout_lidar.hpp"
#include "tools/runner/vlm_fault_reasoner.hpp"

namespace dvlc::tools {

using nlohmann::json;

namespace {

constexpr double kSameTargetM = 1.0;  // DESIGN.md: reported within 1.0 m of the truth

double r1(double v) { return std::round(v * 10) / 10; }
double dist(const json& pos, double x, double y) {
  return std::hypot(pos[0].get<double>() - x, pos[1].get<double>() - y);
}
bool is(const json& e, const char* event) { return e["event"].get<std::string>() == event; }

// Work the team left undone: door jobs accepted and never finished by anyone,
// requests nobody took, discoveries some robot alive at the end never heard of.
json lost_work(const json& timeline, const std::map<int, const onboard::Agent*>& agents, const std::set<int>& dead) {
  json lost = json::array();
  const auto& tl = timeline;
  auto opened_after = [&](size_t i, const json& pos) {
    for (size_t k = i + 1; k < tl.size(); ++k)
      if (is(tl[k], "door_opened") && dist(pos, tl[k]["position"][0].get<double>(), tl[k]["position"][1].get<double>()) < 1.5)
        return true;
    return false;
  };
  for (size_t i = 0; i < tl.size(); ++i) {
    const json& e = tl[i];
    if (is(e, "assist_accept") && !opened_after(i, e["position"]))
      lost.push_back(fmt::format("robot {} accepted {} at {} s and the door never opened", e["robot"].get<int>(),
                                 e["detail"].get<std::string>(), e["t"].dump()));
    if (is(e, "assist_request")) {
      bool taken = false;
      for (size_t k = i + 1; k < tl.size() && !taken; ++k)
        taken = (is(tl[k], "assist_accept") || is(tl[k], "door_opened")) &&
                dist(e["position"], tl[k]["position"][0].get<double>(), tl[k]["position"][1].get<double>()) < 1.5;
      if (!taken)
        lost.push_back(fmt::format("robot {} requested {} at {} s and nobody took it", e["robot"].get<int>(),
                                   e["detail"].get<std::string>(), e["t"].dump()));
    }
  }
  for (const auto& e : tl) {
    if (!is(e, "discovery")) continue;
    const std::string target = e["detail"].get<std::string>();
    const hal::Vec2 p{e["position"][0].get<double>(), e["position"][1].get<double>()};
    for (const auto& [id, a] : agents)
      if (!dead.count(id) && !a->history().already_found(target, p, kSameTargetM))
        lost.push_back(fmt::format("robot {} never learned of {} found by robot {}", id, target, e["robot"].get<int>()));
  }
  return lost;
}

}  // namespace

FaultSession::FaultSession(FaultPlan plan, uint64_t seed) : plan_(std::move(plan)), seed_(seed) {}
FaultSession::~FaultSession() = default;

void FaultSession::configure_world(sim::WorldOptions& w) const {
  if (plan_.kind == FaultKind::DoorRetry) w.door.pulls_to_open = plan_.count;
}

void FaultSession::configure_bus(onboard::MemoryTeamBus& bus, double base_latency_s) const {
  if (plan_.kind == FaultKind::Loss) bus.set_loss(plan_.probability);
  if (plan_.kind == FaultKind::Drop) bus.set_drop(plan_.probability);
  if (plan_.kind == FaultKind::Latency) bus.set_latency(hal::from_seconds(base_latency_s + plan_.seconds));
}

std::unique_ptr<onboard::Reasoner> FaultSession::wrap_reasoner(int robot, std::unique_ptr<onboard::Reasoner> r,
                                                               const hal::Clock& clock) {
  const auto k = plan_.kind;
  if (k != FaultKind::VlmMalformed && k != FaultKind::VlmTimeout && k != FaultKind::VlmOutage) return r;
  VlmFaultConfig c;
  c.seed = seed_ * 977 + static_cast<uint64_t>(robot);
  c.timeout_s = plan_.vlm_timeout_s;
  c.connect_s = plan_.vlm_connect_s;
  if (k == FaultKind::VlmMalformed) c.malformed = plan_.probability;
  if (k == FaultKind::VlmTimeout) c.timeout = plan_.probability;
  if (k == FaultKind::VlmOutage) {
    c.outage_from_s = plan_.strike_s();
    c.outage_to_s = plan_.strike_s() + plan_.seconds;
  }
  auto faulty = std::make_unique<VlmFaultReasoner>(std::move(r), clock, c);
  vlm_[robot] = faulty.get();
  // Bad replies: validated, retried, answered by the built-in reasoner (the
  // deployed HTTP stack). The outage: no built-in fallback, so the agent
  // itself must keep the robot going while its only model is away.
  std::unique_ptr<onboard::ImmediateAnswerer> fallback;
  if (k != FaultKind::VlmOutage) fallback = std::make_unique<onboard::BuiltinReasoner>(seed_ * 31 + static_cast<uint64_t>(robot));
  return std::make_unique<onboard::ValidatingReasoner>(std::move(faulty), std::move(fallback));
}

hal::RobotHal FaultSession::wrap_hal(int robot, hal::RobotHal hal, const hal::Clock& clock) {
  if (plan_.kind == FaultKind::LidarDropout && robot == plan_.robot && hal.lidar) {
    lidars_.push_back(std::make_unique<DropoutLidar>(*hal.lidar, clock, plan_.strike_s(), plan_.strike_s() + plan_.seconds));
    hal.lidar = lidars_.back().get();
  }
  if (plan_.kind == FaultKind::BlackCamera && robot == plan_.robot)
    for (auto*& cam : hal.cameras) {
      cameras_.push_back(std::make_unique<BlackCamera>(*cam));
      cam = cameras_.back().get();
    }
  return hal;
}

void FaultSession::step(double t, const TeamControl& control) {
  const auto k = plan_.kind;
  if ((k == FaultKind::CanBusOff || k == FaultKind::DriveFault) && struck_s_ < 0 && t >= plan_.strike_s()) {
    struck_s_ = t;
    can_injected_ = control.can_fault && control.can_fault(k == FaultKind::DriveFault);
  }
  if (k != FaultKind::Kill && k != FaultKind::Restart) return;
  if (struck_s_ < 0 && t >= plan_.strike_s()) {
    struck_s_ = t;
    down_.insert(plan_.robot);
    if (k == FaultKind::Kill) dead_.insert(plan_.robot);
    control.kill(plan_.robot);
  }
  if (k == FaultKind::Restart && struck_s_ >= 0 && revived_s_ < 0 && t >= struck_s_ + plan_.seconds) {
    revived_s_ = t;
    down_.erase(plan_.robot);
    control.restart(plan_.robot);
  }
}

json FaultSession::report(const json& timeline, const sim::Scenario& sc, const sim::World& world,
                          const std::map<int, const onboard::Agent*>& agents,
                          const onboard::MemoryTeamBus& bus) const {
  json f;
  f["spec"] = plan_.spec;
  f["name"] = plan_.name();
  f["expected"] = expected_behaviour(plan_);
  f["detect_s"] = nullptr;
  json checks = json::object(), injected = json::object();
  const auto k = plan_.kind;
  const std::string victim = fmt::format("robot {}", plan_.robot);

  if (k == FaultKind::Loss || k == FaultKind::Drop || k == FaultKind::Latency) {
    const auto& ls = bus.loss_stats();
    injected["messages_dropped"] = ls.dropped();  // never delivered, per receiver
    injected["messages_offered"] = ls.offered;
    if (k == FaultKind::Loss) {
      injected["packets_lost"] = ls.packets_lost;
      injected["retransmissions"] = ls.retransmissions;
      injected["messages_delayed"] = ls.delayed;
      injected["state_messages_lost"] = ls.best_effort_lost;
      injected["reliable_given_up"] = ls.gave_up;
      injected["mean_extra_delay_s"] = std::round(ls.mean_extra_delay_s() * 1000.0) / 1000.0;
      injected["max_extra_delay_s"] = std::round(ls.max_extra_delay_s * 1000.0) / 1000.0;
      injected["retransmit_interval_s"] = hal::to_seconds(bus.loss_config().retransmit_interval);
    }
    int spurious = 0;
    for (const auto& e : timeline) spurious += is(e, "teammate_lost");
    injected["teammates_presumed_lost"] = spurious;
  }
  if (k == FaultKind::Kill || k == FaultKind::Restart) {
    injected["at_s"] = r1(struck_s_);
    if (revived_s_ >= 0) injected["restarted_at_s"] = r1(revived_s_);
    double worst = -1;
    bool all = struck_s_ >= 0;
    for (const auto& [id, a] : agents) {
      if (id == plan_.robot) continue;
      double seen = -1;
      for (const auto& e : timeline)
        if (e["robot"].get<int>() == id && is(e, "teammate_lost") && e["detail"] == victim && e["t"].get<double>() >= struck_s_) {
          seen = e["t"].get<double>() - struck_s_;
          break;
        }
      if (seen < 0) all = false;
      worst = std::max(worst, seen);
    }
    if (all) f["detect_s"] = r1(worst);
    checks["all_teammates_marked_it_lost"] = all;
    checks["marked_lost_within_3s"] = all && worst <= 3.0 + 1e-9;
    if (k == FaultKind::Restart && revived_s_ >= 0) {
      double back = -1, running = -1;
      for (const auto& e : timeline) {
        const double t = e["t"].get<double>();
        if (t < revived_s_) continue;
        if (back < 0 && is(e, "teammate_back") && e["detail"] == victim) back = t - revived_s_;
        if (running < 0 && e["robot"].get<int>() == plan_.robot && is(e, "decision")) running = t - revived_s_;
      }
      injected["heard_again_after_s"] = back < 0 ? json() : json(r1(back));
      injected["first_step_after_s"] = running < 0 ? json() : json(r1(running));
      // Catch-up: what the team had found before the restart, known to the fresh agent.
      int before = 0, known = 0;
      const auto it = agents.find(plan_.robot);
      for (const auto& e : timeline)
        if (is(e, "discovery") && e["t"].get<double>() < revived_s_) {
          ++before;
          const hal::Vec2 p{e["position"][0].get<double>(), e["position"][1].get<double>()};
          if (it != agents.end() && it->second->history().already_found(e["detail"].get<std::string>(), p, kSameTargetM)) ++known;
        }
      injected["discoveries_before_restart"] = before;
      injected["known_to_fresh_agent"] = known;
      checks["rejoined"] = running >= 0;
      checks["caught_up"] = known == before;
    }
  }
  if (k == FaultKind::VlmMalformed || k == FaultKind::VlmTimeout || k == FaultKind::VlmOutage) {
    uint64_t calls = 0, malformed = 0, timeouts = 0, unreachable = 0;
    double first_fail = -1;
    int before = 0, during = 0, after = 0;
    double resumed = -1;
    const double from = plan_.strike_s(), to = plan_.strike_s() + plan_.seconds;
    for (const auto& [id, v] : vlm_) {
      const auto& s = v->fault_stats();
      calls += s.calls;
      malformed += s.malformed;
      timeouts += s.timeouts;
      unreachable += s.unreachable;
      if (s.first_failure_s >= 0 && (first_fail < 0 || s.first_failure_s < first_fail)) first_fail = s.first_failure_s;
      for (double t : s.answered_s) {
        if (t < from) ++before;
        else if (t < to) ++during;
        else {
          ++after;
          if (resumed < 0 || t - to < resumed) resumed = t - to;
        }
      }
    }
    injected["model_calls"] = calls;
    injected["malformed"] = malformed;
    injected["timeouts"] = timeouts;
    injected["unreachable"] = unreachable;
    if (k == FaultKind::VlmOutage) {
      if (first_fail >= 0) f["detect_s"] = r1(first_fail - from);
      int steps_during = 0, failed_during = 0;
      std::set<int> stepping;
      for (const auto& e : timeline) {
        const double t = e["t"].get<double>();
        if (t < from || t >= to + plan_.vlm_connect_s) continue;
        if (is(e, "decision") && t < to) {
          ++steps_during;
          stepping.insert(e["robot"].get<int>());
        }
        if (is(e, "fallback") && e["detail"].get<std::string>().find("unreachable") != std::string::npos) ++failed_during;
      }
      injected["failed_calls_seen_by_agents"] = failed_during;
      injected["model_answers"] = {{"before", before}, {"during", during}, {"after", after}};
      injected["steps_during_outage"] = steps_during;
      injected["model_resumed_after_s"] = resumed < 0 ? json() : json(r1(resumed));
      // Every robot took steps meanwhile, or was carrying out a teammate's
      // job (accepted before the outage, not done before its end: a door
      // the manipulator was sent to open takes no exploration step).
      std::map<int, double> on_job;  // robot -> since when
      for (const auto& e : timeline) {
        const double t = e["t"].get<double>();
        if (t >= to || !e.contains("robot")) continue;
        const int robot = e["robot"].get<int>();
        if (is(e, "assist_accept")) on_job[robot] = t;
        else if (is(e, "assist_done") || is(e, "door_opened")) on_job.erase(robot);
      }
      std::set<int> busy;
      for (const auto& [robot, since] : on_job)
        if (since <= from) busy.insert(robot);
      injected["on_a_job_during_outage"] = busy;
      std::set<int> working = stepping;
      working.insert(busy.begin(), busy.end());
      checks["kept_exploring"] = working.size() == agents.size();
      checks["resumed_model"] = after > 0;
    } else if (first_fail >= 0) {
      f["detect_s"] = 0.0;  // the validator sees each bad reply as it arrives
    }
  }
  if (k == FaultKind::LidarDropout) {
    uint64_t dropped = 0;
    for (const auto& l : lidars_) dropped += l->dropped();
    injected["sweeps_dropped"] = dropped;
    injected["collisions"] = world.stats().collisions;
    // The agent's LiDAR watchdog: no fresh sweep -> slowed, then held.
    if (const auto it = agents.find(plan_.robot); it != agents.end()) {
      const auto& s = it->second->scan_watchdog().stats();
      injected["holds"] = s.holds;
      injected["held_s"] = r1(s.held_s);
      injected["longest_sweep_gap_s"] = r1(s.longest_gap_s);
      checks["held_without_fresh_sweeps"] = s.holds > 0;
    }
    f["detected_by"] = "the agent's scan watchdog (ScanWatchdog): slows after 0.6 s, holds after 1.2 s without a fresh sweep";
  }
  if (k == FaultKind::BlackCamera) {
    uint64_t frames = 0;
    for (const auto& c : cameras_) frames += c->frames();
    injected["black_frames"] = frames;
    int by_victim = 0, false_ones = 0;
    for (const auto& e : timeline) {
      if (!is(e, "discovery") || e["robot"].get<int>() != plan_.robot) continue;
      bool room = false;
      for (const auto& r : sc.rooms) room = room || r.type == e["detail"].get<std::string>();
      if (room) continue;
      ++by_victim;
      bool right = false;
      for (const auto& o : sc.objects)
        right = right || (o.cls == e["detail"].get<std::string>() && dist(e["position"], o.position.x, o.position.y) <= kSameTargetM);
      false_ones += !right;
    }
    injected["object_reports_by_robot"] = by_victim;
    injected["false_detections"] = false_ones;
    checks["no_false_detections"] = false_ones == 0;
  }
  if (k == FaultKind::DoorRetry) {
    int failed = 0;
    for (const auto& d : world.doors()) failed += d.failed_pulls();
    injected["failed_pulls"] = failed;
    int opened = 0;
    for (const auto& e : timeline) opened += is(e, "door_opened");
    injected["doors_opened"] = opened;
    checks["retried_and_opened"] = failed > 0 && opened > 0;
  }
  if (k == FaultKind::CanBusOff || k == FaultKind::DriveFault) {
    injected["at_s"] = struck_s_ < 0 ? json() : json(r1(struck_s_));
    injected["on_can"] = can_injected_;
    if (!can_injected_) f["not_injected"] = "no robot on CAN (--direct-actuators?)";
    // The agent's own account: its actuator_fault event after the strike; no
    // job accepted between that and its recovery (if any).
    double seen = -1, back = -1;
    int victim_id = -1, accepted_while_faulted = 0;
    for (const auto& e : timeline) {
      const double t = e["t"].get<double>();
      if (struck_s_ < 0 || t < struck_s_) continue;
      if (seen < 0 && is(e, "actuator_fault")) {
        seen = t;
        victim_id = e["robot"].get<int>();
      }
      if (seen >= 0 && back < 0 && is(e, "actuator_recovered") && e["robot"].get<int>() == victim_id) back = t;
      if (seen >= 0 && back < 0 && is(e, "assist_accept") && e["robot"].get<int>() == victim_id) ++accepted_while_faulted;
    }
    if (seen >= 0) f["detect_s"] = std::round((seen - struck_s_) * 100) / 100;
    injected["recovered_at_s"] = back < 0 ? json() : json(r1(back));
    checks["manipulator_reported_fault"] = seen >= 0;
    checks["no_job_while_faulted"] = seen >= 0 && accepted_while_faulted == 0;
    f["detected_by"] = seen >= 0 ? "the agent's ActuatorHealth (base/arm state Fault)" : "not detected by the agent";
  }
  f["injected"] = injected;
  f["checks"] = checks;
  f["lost"] = lost_work(timeline, agents, dead_);
  return f;
}

}  // namespace dvlc::tools
