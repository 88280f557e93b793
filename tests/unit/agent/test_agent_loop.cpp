// The D-VLC loop (onboard::Agent, three of them) on scripted reasoner replies
// in a small world written here: allocation, explore towards the candidate
// the script picks, execute on a scripted detection, a drone's assistance
// request for a closed door, the manipulator's accept and the door opened in
// the world, and termination only when the scripted reply says so, after
// every target is reported.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <memory>
#include <vector>

#include "onboard/agent/agent.hpp"
#include "onboard/team/memory_team_link.hpp"
#include "sim_hal/sim_robot.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/world.hpp"
#include "tests/unit/agent/scripted_reasoner.hpp"

using namespace dvlc;
using onboard::AgentEvent;
using onboard::AgentEventKind;
using onboard::PromptType;

namespace {

// A hall (drones start here, the closed store door 2 m ahead of them), a
// closet west of it holding the clock (out of every robot's sight at the
// start), a study north of it (the manipulator starts there, out of sight of
// the door) and the store behind the door holding the toolbox.
const char* kScenario = R"(name: agent_loop
size: [12.0, 8.0]
walls:
  - [[0,0],[12,0],[12,8],[0,8],[0,0]]
  - [[0,5],[5,5]]
  - [[6.2,5],[7,5]]
  - [[2,0],[2,3.3]]
  - [[2,4.7],[2,5]]
  - [[7,0],[7,1.5]]
  - [[7,2.6],[7,8]]
doors:
  - {id: store_door, segment: [[7,1.5],[7,2.6]], state: closed}
rooms:
  - {name: closet, type: Bedroom, polygon: [[0,0],[2,0],[2,5],[0,5]]}
  - {name: hall, type: Living Room, polygon: [[2,0],[7,0],[7,5],[2,5]]}
  - {name: study, type: Office, polygon: [[0,5],[7,5],[7,8],[0,8]]}
  - {name: store, type: Garage, polygon: [[7,0],[12,0],[12,8],[7,8]]}
objects:
  - {name: clock, class: clock, position: [1.0, 0.15], size: [0.4, 0.1], height: 1.8}
  - {name: toolbox, class: toolbox, position: [10.5, 5.5], size: [0.6, 0.35], height: 0.4}
robots:
  - {id: 0, start: [5.0, 2.0, 0.0]}
  - {id: 1, start: [5.0, 3.0, 0.0]}
  - {id: 2, start: [1.0, 6.5, 0.0]}
mission:
  instruction: "Find the clock and the toolbox."
  success:
    objects: [clock, toolbox]
    doors_opened: [store_door]
  budget_s: 400
)";

constexpr double kBudgetS = 400.0;
const hal::Vec2 kClock{1.0, 0.15}, kToolbox{10.5, 5.5}, kDoor{7.0, 2.05};

double dist(hal::Vec2 a, hal::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

onboard::RobotDescription describe(int id) {
  onboard::RobotDescription d;
  d.id = id;
  if (id < 2) {
    d.robot_type = "drone";
    d.description = "Quadcopter with four cameras and a LiDAR; no arm.";
    d.function = {"search", "fly"};
  } else {
    d.robot_type = "mobile_manipulator";
    d.description = "Wheeled base with a six-joint arm; opens doors.";
    d.function = {"search", "navigate", "open_door", "pick_up", "place"};
  }
  return d;
}

onboard::AgentConfig config_for(int id, const sim::Scenario& sc, const onboard::GridSpec& grid) {
  onboard::AgentConfig c;
  c.self = describe(id);
  for (int i = 0; i < 3; ++i) c.team.push_back(describe(i));
  c.leader = 0;
  c.geofence = {-0.5, -0.5, sc.size.x + 0.5, sc.size.y + 0.5};
  c.grid = grid;
  const bool drone = id < 2;
  c.mapper.voxel = grid.resolution;
  c.mapper.min_z = drone ? 1.1 : 0.1;
  c.mapper.max_z = drone ? 1.8 : 1.3;
  const double radius = drone ? 0.3 : 0.35;
  c.astar.inflation_radius = radius + 0.1;
  c.local.max_speed = drone ? 2.0 : 0.8;
  c.local.max_accel = drone ? 2.0 : 1.0;
  c.local.radius = radius;
  return c;
}

// "explore (x, y)" or "explore <label> (x, y)" -> (x, y).
std::optional<hal::Vec2> decision_point(const std::string& detail) {
  const auto at = detail.rfind('(');
  double x = 0, y = 0;
  if (at == std::string::npos || std::sscanf(detail.c_str() + at, "(%lf, %lf)", &x, &y) != 2) return std::nullopt;
  return hal::Vec2{x, y};
}

struct MissionRun {
  sim::Scenario scenario;
  std::unique_ptr<sim::World> world;
  std::unique_ptr<onboard::MemoryTeamBus> bus;
  test::Script script;
  std::vector<std::unique_ptr<sim::SimRobot>> robots;
  std::vector<std::unique_ptr<test::ScriptedReasoner>> reasoners;
  std::vector<std::unique_ptr<onboard::MemoryTeamLink>> links;
  std::vector<std::unique_ptr<onboard::Agent>> agents;
  std::vector<AgentEvent> events;
  // Explore decisions whose goal is not where the delivered pick was.
  std::vector<std::string> explore_mismatches;
  int explore_checked = 0, explore_redirected = 0;
  std::map<int, hal::Vec2> last_goal;  // robot -> its latest decided goal
  std::map<int, std::vector<std::pair<double, hal::Vec2>>> track;  // robot -> (t, position)
  // When set and true for (robot, t), that robot's agent is not ticked: it
  // neither sees nor says anything (a hung or killed daemon); its body holds.
  std::function<bool(int, double)> silenced;
  // Applied to each robot's configuration before its agent is made.
  std::function<void(onboard::AgentConfig&)> tweak;

  bool all_done() const {
    return std::all_of(agents.begin(), agents.end(), [](const auto& a) { return a->done(); });
  }

  void build() {
    auto r = sim::load_scenario_text(kScenario, "agent_loop.yaml");
    ASSERT_TRUE(r.ok()) << r.error_text();
    scenario = r.scenario;
    world = std::make_unique<sim::World>(scenario);
    const hal::Clock& clock = world->clock();
    bus = std::make_unique<onboard::MemoryTeamBus>(clock, hal::from_seconds(0.05), 0.0, 11);
    onboard::GridSpec grid;
    grid.resolution = 0.1;
    grid.origin_x = grid.origin_y = -2.0;
    grid.width = static_cast<int>(std::ceil((scenario.size.x + 4.0) / grid.resolution));
    grid.height = static_cast<int>(std::ceil((scenario.size.y + 4.0) / grid.resolution));
    script.grid = grid;
    script.targets = {"clock", "toolbox"};
    script.detectors = {0, 1};  // the drones search; the manipulator's views report nothing
    script.interest = {{0, {1.0, 2.0}}, {1, {10.0, 4.0}}, {2, {0.8, 7.2}}};
    for (int id = 0; id < 3; ++id) {
      auto type = id < 2 ? sim::BodyType::Drone : sim::BodyType::MobileManipulator;
      auto scfg = sim::SimRobotConfig::for_type(id, type);
      scfg.lidar.columns = 900;
      scfg.lidar_rate_hz = 4.0;
      if (id < 2) {
        scfg.drone.max_speed = 2.0;
        scfg.drone.max_accel = 2.0;
        scfg.drone.radius = 0.3;
      } else {
        scfg.base.max_speed = 0.8;
        scfg.base.radius = 0.35;
      }
      robots.push_back(sim::SimRobot::create(*world, scfg));
      reasoners.push_back(std::make_unique<test::ScriptedReasoner>(script, clock, id));
      links.push_back(std::make_unique<onboard::MemoryTeamLink>(*bus, id));
      onboard::AgentConfig cfg = config_for(id, scenario, grid);
      if (tweak) tweak(cfg);
      agents.push_back(std::make_unique<onboard::Agent>(cfg, robots.back()->hal(),
                                                        *reasoners.back(), *links.back(),
                                                        [this](const AgentEvent& e) { on_event(e); }));
    }
  }

  void on_event(const AgentEvent& e) {
    events.push_back(e);
    if (e.kind != AgentEventKind::Decision) return;
    if (e.detail.rfind("explore", 0) != 0) {
      if (auto g = decision_point(e.detail)) last_goal[e.robot] = *g;
      return;
    }
    // An explore decision is made on the reply just delivered: its goal must
    // be the candidate the script picked.
    const auto& pick = reasoners[e.robot]->last_delivered_pick();
    const auto goal = decision_point(e.detail);
    if (!pick || !goal) return;
    ++explore_checked;
    // A teammate's goal near the pick (the conflict check): the agent takes
    // a separated alternative instead.
    auto conflicting = [&](hal::Vec2 p) {
      for (const auto& [id, g] : last_goal)
        if (id != e.robot && dist(g, p) < onboard::AgentConfig{}.conflict_distance) return true;
      return false;
    };
    const bool redirected = conflicting(*pick) && !conflicting(*goal);
    if (redirected) ++explore_redirected;
    last_goal[e.robot] = *goal;
    if (dist(*pick, *goal) > 0.6 && !redirected)
      explore_mismatches.push_back("robot " + std::to_string(e.robot) + " at t=" +
                                   std::to_string(hal::to_seconds(e.time)) + ": " + e.detail + ", script picked (" +
                                   std::to_string(pick->x) + ", " + std::to_string(pick->y) + ")");
  }

  void run() {
    for (auto& a : agents) a->start_mission(scenario.mission.instruction);
    while (world->time_s() < kBudgetS && !all_done()) {
      for (int i = 0; i < 5; ++i) world->step();
      for (size_t i = 0; i < agents.size(); ++i) {
        if (silenced && silenced(static_cast<int>(i), world->time_s())) {
          agents[i]->halt();
          continue;
        }
        agents[i]->tick();
        const auto p = robots[i]->body().pose();
        track[static_cast<int>(i)].push_back({world->time_s(), {p.x, p.y}});
      }
    }
    for (auto& a : agents) a->halt();
  }

  std::vector<const AgentEvent*> find(AgentEventKind k, int robot = -1, const std::string& detail = "") const {
    std::vector<const AgentEvent*> out;
    for (const auto& e : events)
      if (e.kind == k && (robot < 0 || e.robot == robot) && (detail.empty() || e.detail == detail)) out.push_back(&e);
    return out;
  }
  // Closest approach of a robot to p at or after t0.
  double closest(int robot, hal::Vec2 p, double t0) const {
    double best = 1e9;
    for (const auto& [t, q] : track.at(robot))
      if (t >= t0) best = std::min(best, dist(p, q));
    return best;
  }
  std::string timeline() const {
    std::string s;
    for (const auto& e : events)
      if (e.kind != AgentEventKind::Mode)
        s += std::to_string(hal::to_seconds(e.time)) + " r" + std::to_string(e.robot) + " " + onboard::to_string(e.kind) +
             " " + e.detail + "\n";
    return s;
  }
};

double t_of(const AgentEvent* e) { return hal::to_seconds(e->time); }

void check_allocation(const MissionRun& r) {
  int leader = 0, reviews = 0;
  for (const auto& e : r.script.log) {
    if (e.type == PromptType::LeaderDecomposition) {
      EXPECT_EQ(e.robot, 0) << "only the leader decomposes";
      ++leader;
    }
    if (e.type == PromptType::FollowerReview) {
      EXPECT_NE(e.robot, 0);
      EXPECT_EQ(e.manipulator_variant, e.robot == 2) << "robot " << e.robot;
      ++reviews;
    }
  }
  EXPECT_EQ(leader, 1) << "every follower accepted the first proposal";
  EXPECT_EQ(reviews, 2);
  for (int id = 0; id < 3; ++id)
    EXPECT_FALSE(r.find(AgentEventKind::Mode, id, "explore").empty()) << "robot " << id << " never explored";
  // Nothing is explored before the plan is accepted.
  double accepted = 1e9;
  for (const auto& e : r.script.log)
    if (e.type == PromptType::FollowerReview && e.delivered_s >= 0) accepted = std::min(accepted, e.delivered_s);
  for (const auto& e : r.script.log)
    if (e.type == PromptType::ExplorationSelection) {
      EXPECT_GE(e.asked_s, accepted);
    }
}

void check_explore(const MissionRun& r) {
  EXPECT_GE(r.explore_checked, 3) << r.timeline();
  EXPECT_TRUE(r.explore_mismatches.empty()) << r.explore_mismatches.front();
  // Drone 0 was sent towards the closet: its first explore goal is reached.
  auto ex = r.find(AgentEventKind::Decision, 0);
  const AgentEvent* first = nullptr;
  for (const auto* e : ex)
    if (e->detail.rfind("explore", 0) == 0) {
      first = e;
      break;
    }
  ASSERT_NE(first, nullptr) << r.timeline();
  const auto goal = decision_point(first->detail);
  ASSERT_TRUE(goal);
  const double d0 = dist(*goal, r.track.at(0).front().second);
  EXPECT_LT(r.closest(0, *goal, t_of(first)), d0 - 1.0) << "drone 0 did not head for its explore goal " << first->detail;
}

void check_execute(const MissionRun& r) {
  for (const auto& [cls, truth] : {std::pair{std::string("clock"), kClock}, std::pair{std::string("toolbox"), kToolbox}}) {
    // The first scripted detection of the class, and who got it.
    const test::ScriptLogEntry* det = nullptr;
    for (const auto& e : r.script.log)
      if (e.type == PromptType::Verification && e.reply.value("found", false) && e.reply.value("object", "") == cls &&
          e.delivered_s >= 0) {
        det = &e;
        break;
      }
    ASSERT_NE(det, nullptr) << cls << " never detected\n" << r.timeline();
    EXPECT_LT(det->robot, 2) << cls << " should be found by a drone";
    const auto disc = r.find(AgentEventKind::Discovery, -1, cls);
    // Two drones verifying in the same tick may both report it (each learns
    // of the other's report only afterwards); no one else does.
    ASSERT_GE(disc.size(), 1u) << cls << " never reported\n" << r.timeline();
    EXPECT_LE(disc.size(), 2u);
    for (const auto* d : disc) EXPECT_LT(d->robot, 2);
    EXPECT_EQ(disc[0]->robot, det->robot);
    EXPECT_GE(t_of(disc[0]), det->delivered_s) << "reported before it was detected";
    EXPECT_LT(dist(disc[0]->position, truth), 1.0) << cls << " grounded at " << disc[0]->position.x << ","
                                                   << disc[0]->position.y;
    // Execute: a step counted and a mode change at the report, then the
    // drone goes to the grounded target.
    bool step = false;
    for (const auto* e : r.find(AgentEventKind::Decision, det->robot, "execute")) step = step || e->time == disc[0]->time;
    EXPECT_TRUE(step) << "no execute step at the report of " << cls;
    bool mode = false;
    for (const auto* e : r.find(AgentEventKind::Mode, det->robot, "execute")) mode = mode || e->time >= disc[0]->time;
    EXPECT_TRUE(mode) << "never in execute mode after reporting " << cls;
    // Unless the mission ended right after the report (the last target).
    const auto term = r.find(AgentEventKind::Termination);
    if (term.empty() || t_of(term[0]) - t_of(disc[0]) > 5.0) {
      EXPECT_LT(r.closest(det->robot, disc[0]->position, t_of(disc[0])), 1.6) << "did not go to the " << cls;
    }
  }
}

void check_request_accept(const MissionRun& r) {
  std::vector<const AgentEvent*> req;
  for (const auto* e : r.find(AgentEventKind::AssistRequest, -1, "open_door"))
    if (dist(e->position, kDoor) < 1.0) req.push_back(e);
  ASSERT_FALSE(req.empty()) << r.timeline();
  EXPECT_LT(req[0]->robot, 2) << "the request comes from a drone (it cannot open doors)";
  const auto acc = r.find(AgentEventKind::AssistAccept, -1, "open_door");
  ASSERT_EQ(acc.size(), 1u) << "exactly one helper\n" << r.timeline();
  EXPECT_EQ(acc[0]->robot, 2);
  EXPECT_GT(acc[0]->time, req[0]->time);
  EXPECT_LT(dist(acc[0]->position, kDoor), 1.0);
  bool assist = false;
  for (const auto* e : r.find(AgentEventKind::Mode, 2, "assist")) assist = assist || e->time >= acc[0]->time;
  EXPECT_TRUE(assist) << "manipulator not in assist mode after accepting";
  const auto opened = r.find(AgentEventKind::DoorOpened, 2);
  ASSERT_EQ(opened.size(), 1u) << r.timeline();
  EXPECT_GT(opened[0]->time, acc[0]->time);
  // The world agrees: the door swung open, by robot 2's arm.
  const auto* door = r.world->find_door("store_door");
  ASSERT_NE(door, nullptr);
  EXPECT_EQ(door->phase(), sim::DoorPhase::Open);
  bool world_event = false;
  for (const auto& e : r.world->events())
    if (e.kind == sim::WorldEvent::Kind::DoorOpened && e.door == "store_door") {
      world_event = true;
      EXPECT_EQ(e.robot, 2);
      EXPECT_LE(hal::to_seconds(e.t), t_of(opened[0]));
      EXPECT_GT(hal::to_seconds(e.t), t_of(acc[0]));
    }
  EXPECT_TRUE(world_event);
}

void check_termination(const MissionRun& r) {
  const auto term = r.find(AgentEventKind::Termination);
  ASSERT_GE(term.size(), 1u) << "nobody declared the end\n" << r.timeline();
  // Robots whose yes replies arrive in the same tick may both declare it.
  for (const auto* t : term) {
    EXPECT_NEAR(t_of(t), t_of(term[0]), 0.11);
    bool own_yes = false;
    for (const auto& e : r.script.log)
      own_yes = own_yes || (e.type == PromptType::Termination && e.robot == t->robot && e.reply.value("task_over", false) &&
                            std::fabs(e.delivered_s - t_of(t)) < 0.11);
    EXPECT_TRUE(own_yes) << "robot " << t->robot << " terminated without a yes reply";
  }
  for (const auto* d : r.find(AgentEventKind::Discovery)) EXPECT_LE(d->time, term[0]->time);
  EXPECT_FALSE(r.find(AgentEventKind::Discovery, -1, "clock").empty());
  EXPECT_FALSE(r.find(AgentEventKind::Discovery, -1, "toolbox").empty());
  // Replies that said "not over" ended nothing, even the one with every target in.
  int not_over = 0, held = 0;
  const test::ScriptLogEntry* yes = nullptr;
  for (const auto& e : r.script.log) {
    if (e.type != PromptType::Termination || e.delivered_s < 0) continue;
    if (e.reply.value("task_over", false)) {
      if (!yes) yes = &e;
      continue;
    }
    ++not_over;
    EXPECT_LT(e.delivered_s, t_of(term[0]) + 1e-9);
    if (r.script.all_targets_in(e.request_user.value("key_action_history", onboard::Json::array()))) ++held;
  }
  EXPECT_GE(not_over, 1);
  EXPECT_EQ(held, 1) << "the held reply had full evidence and did not end the mission";
  ASSERT_NE(yes, nullptr);
  EXPECT_NEAR(t_of(term[0]), yes->delivered_s, 0.11) << "terminated at the first yes reply";
  // Evidence of all robots: the deciding request's history holds both
  // targets although each was reported by one drone only.
  EXPECT_TRUE(r.script.all_targets_in(yes->request_user.value("key_action_history", onboard::Json::array())));
  // Everyone stops.
  EXPECT_TRUE(r.all_done());
  for (const auto& a : r.agents) EXPECT_EQ(a->status().phase, onboard::Phase::Done);
  EXPECT_LT(r.world->time_s(), kBudgetS);
}

}  // namespace

// One mission (a few seconds of wall time), every aspect checked on it.
TEST(AgentLoop, ScriptedRepliesDriveExploreExecuteRequestAcceptTerminate) {
  MissionRun r;
  r.build();
  if (HasFatalFailure()) return;
  r.run();
  {
    SCOPED_TRACE("allocation");
    check_allocation(r);
  }
  {
    SCOPED_TRACE("explore");
    check_explore(r);
  }
  {
    SCOPED_TRACE("execute");
    check_execute(r);
  }
  {
    SCOPED_TRACE("request/accept");
    check_request_accept(r);
  }
  {
    SCOPED_TRACE("terminate");
    check_termination(r);
  }
}

// The manipulator goes silent right after it accepted the door job (a killed
// daemon), and comes back 20 s later. The drone that asked must notice and put
// the job up again as soon as the helper counts as lost (teammate_silence_s),
// not only at its periodic re-request; the mission still ends with the door
// opened.
TEST(AgentLoop, ADoorJobOfALostHelperIsAskedForAgainAtOnce) {
  MissionRun r;
  r.build();
  if (HasFatalFailure()) return;
  double accepted_at = -1;
  r.silenced = [&](int robot, double t) {
    if (accepted_at < 0) {
      const auto acc = r.find(AgentEventKind::AssistAccept, 2, "open_door");
      if (!acc.empty()) accepted_at = t_of(acc[0]);
    }
    return robot == 2 && accepted_at >= 0 && t > accepted_at && t < accepted_at + 20.0;
  };
  r.run();
  ASSERT_GE(accepted_at, 0) << "the manipulator never accepted\n" << r.timeline();
  const auto lost = r.find(AgentEventKind::TeammateLost, -1, "robot 2");
  ASSERT_FALSE(lost.empty()) << r.timeline();
  const auto again = r.find(AgentEventKind::AssistRequest, -1, "open_door (helper lost)");
  ASSERT_FALSE(again.empty()) << "the lost helper's job was not put up again\n" << r.timeline();
  EXPECT_LT(again[0]->robot, 2);
  const double silence = onboard::AgentConfig{}.teammate_silence_s;
  EXPECT_LT(t_of(again[0]) - accepted_at, silence + 1.5) << r.timeline();
  EXPECT_FALSE(r.find(AgentEventKind::DoorOpened, 2).empty()) << "door never opened after the helper came back\n"
                                                            << r.timeline();
  EXPECT_TRUE(r.all_done()) << r.timeline();
}

// The same, but the team link reports the helper gone (DDS liveliness lapsed,
// as dvlcd forwards it): the job is put up again at once, before any silence
// timer could have run out.
TEST(AgentLoop, ATeammateReportedLostByTheLinkReleasesItsDoorJobAtOnce) {
  MissionRun r;
  r.build();
  if (HasFatalFailure()) return;
  double accepted_at = -1;
  bool told = false;
  r.silenced = [&](int robot, double t) {
    if (accepted_at < 0) {
      const auto acc = r.find(AgentEventKind::AssistAccept, 2, "open_door");
      if (!acc.empty()) accepted_at = t_of(acc[0]);
    }
    const bool silent = accepted_at >= 0 && t > accepted_at && t < accepted_at + 20.0;
    // 0.3 s in, once its last messages (0.05 s bus latency) have arrived:
    // the link's liveliness lease lapses only after the writer fell silent.
    if (silent && !told && t > accepted_at + 0.3) {
      told = true;
      for (int i = 0; i < 2; ++i) r.agents[i]->teammate_lost(2);
    }
    return robot == 2 && silent;
  };
  r.run();
  ASSERT_GE(accepted_at, 0) << r.timeline();
  const auto again = r.find(AgentEventKind::AssistRequest, -1, "open_door (helper lost)");
  ASSERT_FALSE(again.empty()) << r.timeline();
  EXPECT_LT(t_of(again[0]) - accepted_at, 0.8) << r.timeline();
  EXPECT_TRUE(r.all_done()) << r.timeline();
}

// While the model picks the first exploration target (0.5 s of scripted
// latency), a drone does not hover at its start: it already heads for the
// geometric choice (no goal claimed, no step counted), and the reply's pick
// replaces it.
TEST(AgentLoop, TheBodyMovesWhileTheExplorationChoiceIsPending) {
  MissionRun r;
  r.build();
  if (HasFatalFailure()) return;
  r.run();
  auto position_at = [&](int robot, double t) {
    hal::Vec2 p{};
    for (const auto& [ts, q] : r.track.at(robot))
      if (ts <= t) p = q;
    return p;
  };
  for (int robot = 0; robot < 2; ++robot) {
    const test::ScriptLogEntry* first = nullptr;
    for (const auto& e : r.script.log)
      if (e.robot == robot && e.type == PromptType::ExplorationSelection) {
        first = &e;
        break;
      }
    ASSERT_NE(first, nullptr) << "robot " << robot << " never asked where to explore";
    ASSERT_GE(first->delivered_s, 0.0);
    const double moved = dist(position_at(robot, first->asked_s), position_at(robot, first->delivered_s));
    // From rest, the trajectory planner's first plan and the 2 m/s^2 ramp
    // make a few cm in those 0.5 s (without the provisional move: 0).
    EXPECT_GT(moved, 0.02) << "robot " << robot << " stood still from " << first->asked_s << " to " << first->delivered_s
                          << " s";
  }
  check_explore(r);  // the picks delivered are still the goals taken
}

// Scene summaries (the room descriptions) come every summary_period_s, and
// sooner where the robot has gone summary_distance_m since the last one (set
// in the YAML; off by default): a drone at 2 m/s crosses a small room
// between two periods.
TEST(AgentLoop, ASceneIsDescribedOnceTheRobotHasGoneTheSummaryDistance) {
  auto summaries = [](double distance_m, double& flown_m) {
    MissionRun r;
    r.tweak = [distance_m](onboard::AgentConfig& c) { c.summary_distance_m = distance_m; };
    r.build();
    r.run();
    int n = 0;
    flown_m = 0;
    for (int robot = 0; robot < 2; ++robot) {
      for (const auto& e : r.script.log) n += e.robot == robot && e.type == PromptType::TaskSummary;
      const auto& tr = r.track.at(robot);
      for (size_t i = 1; i < tr.size(); ++i) flown_m += dist(tr[i - 1].second, tr[i].second);
    }
    return n;
  };
  double flown_period = 0, flown_distance = 0;
  const int by_period = summaries(0.0, flown_period);
  if (HasFatalFailure()) return;
  const int with_distance = summaries(3.0, flown_distance);
  if (HasFatalFailure()) return;
  // The same flights (the summaries steer nothing here), about 20 m for
  // each drone in 35 s: a third more summaries or better.
  EXPECT_NEAR(flown_period, flown_distance, 1e-6);
  EXPECT_GE(3 * with_distance, 4 * by_period) << by_period << " by the period, " << with_distance << " with the distance";
}
