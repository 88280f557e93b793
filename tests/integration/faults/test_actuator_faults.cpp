// Actuator faults and LiDAR dropout against real agents (issue 9, expected
// behaviour in docs/faults.md), in the small building of the security tests
// with the manipulator's base and arm on CAN (CanActuators master, simulated
// CiA 402 drives on a memory bus). A scripted door request (robot 0's own
// link) puts the manipulator into a door job; the fault strikes while its
// wheels turn. Checked on the drives' outputs (the device side) and on what
// the team hears (a tap on the team bus).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tests/integration/security/security_world.hpp"
#include "tools/runner/can_manipulator.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace dvlc::sectest;
using tools::CanDrive;
using tools::CanManipulator;

namespace {

constexpr int kManipulator = 2;
constexpr double kAtRest = 1e-3;  // rad/s at a drive's output
// Bus-off: the drives quick-stop when the master's heartbeat is missing
// (300 ms consumer timeout) and ramp down; a faulted drive stops at once
// and the agent quick-stops the others at its next tick.
constexpr double kBusOffStopWithinS = 0.8;
constexpr double kDriveFaultStopWithinS = 0.5;
constexpr double kDetectWithinS = 1.0;
constexpr uint32_t kScriptedIds = 777;  // the test's own requests; an agent's ids count from 1  // the agent's ActuatorFault event after the strike

struct Rig {
  std::unique_ptr<SecurityWorld> world;
  std::unique_ptr<CanManipulator> can;
  std::unique_ptr<MemoryTeamLink> tap;  // hears every team message
  std::vector<std::pair<int, TeamMessage>> heard;
  std::optional<AssistAcceptMsg> job;  // the door job the manipulator accepted (its own acceptance)

  double max_output() {
    double m = 0;
    for (int i = 0; i < tools::kCanDrives; ++i)
      m = std::max(m, std::abs(can->drive(static_cast<CanDrive>(i)).output_velocity()));
    return m;
  }
  void listen() {
    while (auto e = tap->receive()) heard.emplace_back(e->sender, e->body);
  }
  void run_for(double s, const std::function<void()>& each = {}) {
    const double end = world->time_s() + s;
    while (world->time_s() < end) {
      world->tick();
      listen();
      if (each) each();
    }
  }
  Robot& manipulator() { return world->robot(kManipulator); }
  bool event_after(AgentEventKind k, double t, int robot = kManipulator) {
    for (const auto& e : world->robot(robot).events)
      if (e.kind == k && hal::to_seconds(e.time) >= t) return true;
    return false;
  }
  double first_event(AgentEventKind k, double t, int robot = kManipulator) {
    for (const auto& e : world->robot(robot).events)
      if (e.kind == k && hal::to_seconds(e.time) >= t) return hal::to_seconds(e.time);
    return -1;
  }
};

std::unique_ptr<Rig> make_rig() {
  auto rig = std::make_unique<Rig>();
  SecurityWorldOptions o;
  Rig* r = rig.get();
  o.before_agent = [r](sim::World& world, Robot& robot) {
    if (robot.drone) return;
    auto a = CanManipulator::attach(world, *robot.sim);
    if (!a.manipulator) throw std::runtime_error(a.status.message);
    r->can = std::move(a.manipulator);
  };
  o.before_world_step = [r] {
    if (r->can) r->can->step();
  };
  rig->world = std::make_unique<SecurityWorld>(o);
  rig->tap = std::make_unique<MemoryTeamLink>(rig->world->bus(), 9);
  return rig;
}

AssistRequestMsg door_request(uint32_t id) {
  return AssistRequestMsg{id, "closed door", {5.0, 3.0}, {5.75, 3.0}, "open_door", kManipulator};
}

// Starts the mission, asks the manipulator (from robot 0's link) to open the
// west door and runs until its wheels turn on the way there.
void start_door_job(Rig& rig) {
  ASSERT_TRUE(rig.can);
  auto st = tools::bring_up(rig.world->world(), {rig.can.get()});
  ASSERT_TRUE(st) << st.message;
  rig.world->start_mission();
  rig.run_for(8.0);
  rig.world->robot(0).raw_link->publish(door_request(777));
  const double until = rig.world->time_s() + 20.0;
  while (rig.world->time_s() < until &&
         !(rig.manipulator().agent->status().mode == Mode::Assist && rig.max_output() > 1.0))
    rig.run_for(0.1);
  ASSERT_EQ(rig.manipulator().agent->status().mode, Mode::Assist) << "the manipulator never took the door job";
  ASSERT_GT(rig.max_output(), 1.0) << "the manipulator's wheels are not turning";
  // (Robot 0 may have asked for the same door itself: the job is whichever request was accepted.)
  for (const auto& [from, m] : rig.heard)
    if (const auto* a = std::get_if<AssistAcceptMsg>(&m); a && from == kManipulator) rig.job = *a;
  ASSERT_TRUE(rig.job) << "no AssistAccept heard from the manipulator";
}

// The job's requester (an agent, not the script) asked for a door again after heard[heard_from].
bool asked_again(const Rig& rig, size_t heard_from) {
  for (size_t i = heard_from; i < rig.heard.size(); ++i)
    if (const auto* q = std::get_if<AssistRequestMsg>(&rig.heard[i].second))
      if (rig.heard[i].first == rig.job->requester && q->capability == "open_door" && q->request_id < kScriptedIds)
        return true;
  return false;
}

bool done_failed(const Rig& rig) {
  for (const auto& [from, m] : rig.heard)
    if (const auto* d = std::get_if<AssistDoneMsg>(&m))
      if (from == kManipulator && d->request_id == rig.job->request_id && d->requester == rig.job->requester &&
          !d->success)
        return true;
  return false;
}

bool said_fault_state(const Rig& rig) {
  for (const auto& [from, m] : rig.heard)
    if (const auto* s = std::get_if<RobotStateMsg>(&m))
      if (from == kManipulator && s->mode == kFaultMode) return true;
  return false;
}

bool teammate_knows_of_fault(SecurityWorld& w, int robot) {
  for (const auto& h : w.robot(robot).agent->history().entries())
    if (h.action_robot_id == kManipulator && h.statement.find("actuator fault") != std::string::npos) return true;
  return false;
}

// After the strike: the time until every drive output is at rest, and
// whether anything moved again before `until_s`.
struct StopWatch {
  double strike_s = 0, stopped_s = -1, moved_again = 0;
  void sample(double t, double out) {
    if (stopped_s < 0 && out < kAtRest) stopped_s = t;
    else if (stopped_s >= 0) moved_again = std::max(moved_again, out);
  }
};

}  // namespace

// CAN bus-off while the manipulator drives to a door: every drive at rest
// within kBusOffStopWithinS, the fault seen by the agent and told to the team,
// the job given back (failed AssistDone), no new job while faulted; when the
// bus recovers the manipulator says so and takes door jobs again.
TEST(ActuatorFaults, BusOffStopsTheManipulatorReleasesItsJobAndItRejoinsAfterRecovery) {
  auto rig = make_rig();
  start_door_job(*rig);
  if (HasFatalFailure()) return;
  StopWatch sw;
  sw.strike_s = rig->world->time_s();
  rig->can->set_bus_off(true);
  rig->run_for(4.0, [&] { sw.sample(rig->world->time_s(), rig->max_output()); });

  ASSERT_GE(sw.stopped_s, 0) << "drives still turning " << rig->max_output() << " rad/s after bus-off";
  const double stop_after = sw.stopped_s - sw.strike_s;
  std::printf("bus-off: drives at rest %.0f ms after the strike\n", stop_after * 1000);
  EXPECT_LE(stop_after, kBusOffStopWithinS);
  EXPECT_LT(sw.moved_again, kAtRest) << "something moved again while the bus was off";
  const double seen = rig->first_event(AgentEventKind::ActuatorFault, sw.strike_s);
  ASSERT_GE(seen, 0) << "the agent never noticed the bus-off";
  std::printf("bus-off: the agent reported it %.0f ms after the strike\n", (seen - sw.strike_s) * 1000);
  EXPECT_LE(seen - sw.strike_s, kDetectWithinS);
  EXPECT_TRUE(done_failed(*rig)) << "the door job was not given back";
  EXPECT_TRUE(said_fault_state(*rig));
  EXPECT_TRUE(teammate_knows_of_fault(*rig->world, 0));
  EXPECT_TRUE(teammate_knows_of_fault(*rig->world, 1));
  EXPECT_EQ(rig->manipulator().agent->status().mode, Mode::Idle);
  EXPECT_TRUE(rig->manipulator().agent->actuator_health().faulted());

  // Asked again while faulted: not accepted.
  const double asked = rig->world->time_s();
  rig->world->robot(0).raw_link->publish(door_request(778));
  rig->run_for(3.0, [&] { sw.sample(rig->world->time_s(), rig->max_output()); });
  EXPECT_FALSE(rig->event_after(AgentEventKind::AssistAccept, asked)) << "a faulted manipulator took a job";
  EXPECT_LT(sw.moved_again, kAtRest);

  // The bus recovers: a probe re-enables the drives, the agent rejoins.
  const double recovered_bus = rig->world->time_s();
  rig->can->set_bus_off(false);
  rig->run_for(12.0);
  const double back = rig->first_event(AgentEventKind::ActuatorRecovered, recovered_bus);
  ASSERT_GE(back, 0) << rig->manipulator().agent->actuator_health().status();
  std::printf("bus recovered: the agent rejoined %.1f s later\n", back - recovered_bus);
  EXPECT_FALSE(rig->manipulator().agent->actuator_health().faulted());
  const double asked_again = rig->world->time_s();
  rig->world->robot(0).raw_link->publish(door_request(779));
  rig->run_for(3.0);
  EXPECT_TRUE(rig->event_after(AgentEventKind::AssistAccept, asked_again)) << "the recovered manipulator took no job";
}

// A wheel drive that faults mid-motion (and refuses to come back): all drives
// at rest within kDriveFaultStopWithinS, reported, the job given back; the
// recovery probes never bring it back and nothing moves for the rest of the run.
TEST(ActuatorFaults, DriveFaultMidMotionStopsEverythingAndTheJobIsGivenBack) {
  auto rig = make_rig();
  start_door_job(*rig);
  if (HasFatalFailure()) return;
  StopWatch sw;
  sw.strike_s = rig->world->time_s();
  rig->can->inject_drive_fault(CanDrive::LeftWheel, CanManipulator::kDefaultFaultCode, /*permanent=*/true);
  rig->run_for(3.0, [&] { sw.sample(rig->world->time_s(), rig->max_output()); });

  ASSERT_GE(sw.stopped_s, 0) << "drives still turning " << rig->max_output() << " rad/s after the drive fault";
  const double stop_after = sw.stopped_s - sw.strike_s;
  std::printf("drive fault: drives at rest %.0f ms after the fault\n", stop_after * 1000);
  EXPECT_LE(stop_after, kDriveFaultStopWithinS);
  const double seen = rig->first_event(AgentEventKind::ActuatorFault, sw.strike_s);
  ASSERT_GE(seen, 0) << "the agent never noticed the drive fault";
  EXPECT_LE(seen - sw.strike_s, kDetectWithinS);
  EXPECT_TRUE(done_failed(*rig)) << "the door job was not given back";
  EXPECT_TRUE(said_fault_state(*rig));
  EXPECT_TRUE(teammate_knows_of_fault(*rig->world, 0));

  const double asked = rig->world->time_s();
  const size_t heard_before = rig->heard.size();
  rig->world->robot(0).raw_link->publish(door_request(778));
  rig->run_for(12.0, [&] { sw.sample(rig->world->time_s(), rig->max_output()); });
  if (rig->job->requester != 0 || rig->job->request_id != 777) {
    // The job was robot 0's own request: robot 0 asks again (the request retry period, 25 s).
    for (double until = rig->world->time_s() + 30; rig->world->time_s() < until && !asked_again(*rig, heard_before);)
      rig->run_for(0.5, [&] { sw.sample(rig->world->time_s(), rig->max_output()); });
    EXPECT_TRUE(asked_again(*rig, heard_before)) << "the requester never asked again after the failed job";
  }
  EXPECT_FALSE(rig->event_after(AgentEventKind::AssistAccept, asked)) << "a faulted manipulator took a job";
  EXPECT_LT(sw.moved_again, kAtRest) << "something moved while the drive was faulted";
  EXPECT_TRUE(rig->manipulator().agent->actuator_health().faulted());
  EXPECT_GE(rig->manipulator().agent->actuator_health().stats().probes, 2u);
  EXPECT_FALSE(rig->event_after(AgentEventKind::ActuatorRecovered, sw.strike_s));
}
