// dvlcd's stop and restart, as processes: a real dvlc-world (hal: sim) with
// the manipulator's wheels on simulated CiA 402 drives over its UDP CAN bus,
// and a real dvlcd driving them. Mid-motion the test sends SIGTERM (SIGINT
// the same way) and checks, each from its own side:
//  - the daemon exits 0;
//  - the world's drive trace: both wheel drives left operation-enabled by a
//    quick stop the daemon commanded (the drives' own heartbeat and command
//    timeouts never fired) and stand still, the body at zero velocity;
//  - the team: a teammate's link (the test's) got the robot's "idle" state
//    and saw it leave cleanly (disposed: left, not lost);
//  - the state directory: history.json (entries, steps, the map's spec and
//    checksum) and map.bin; the restarted daemon's agent holds exactly that
//    (its RESTORED line is computed from the agent, not from the files);
//  - after the restart the drives stay disabled until the daemon is active,
//    then it moves again and its second save continues the step counter.
#include <gtest/gtest.h>
#include <signal.h>

#include <regex>

#include "drivers/can/steady_clock.hpp"
#include "tests/integration/multiprocess/daemon_team_fixture.hpp"
#include "tools/dvlc/operator_link.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::test {
namespace {

using json = nlohmann::json;

std::string fnv1a(const std::string& bytes) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (unsigned char b : bytes) {
    h ^= b;
    h *= 0x100000001b3ull;
  }
  return fmt::format("{:016x}", h);
}

// What the test's own team link heard of `robot`.
struct Listener {
  std::unique_ptr<onboard::DdsTeamLink> link;
  std::vector<std::pair<long long, onboard::RobotStateMsg>> states;
  std::vector<std::pair<long long, onboard::TeammateEvent::Kind>> events;
  int robot = 2;
  void pump() {
    while (auto e = link->receive())
      if (e->sender == robot)
        if (const auto* s = std::get_if<onboard::RobotStateMsg>(&e->body)) states.emplace_back(now_wall_ms(), *s);
    for (const auto& ev : link->take_teammate_events())
      if (ev.robot == robot) events.emplace_back(now_wall_ms(), ev.kind);
  }
};

// Driving or turning on its wheels.
bool moving(const json& l) {
  return l["live"].get<bool>() && (std::abs(l["v"].get<double>()) > 0.05 || std::abs(l["omega"].get<double>()) > 0.2);
}
bool wheels_enabled(const json& l) {
  for (const auto& w : l["wheels"])
    if (w["state"] != "operation-enabled") return false;
  return !l["wheels"].empty();
}
uint64_t wheel_sum(const json& l, const char* key) {
  uint64_t n = 0;
  for (const auto& w : l["wheels"]) n += w[key].get<uint64_t>();
  return n;
}

// "RESTORED robot=2 steps=41 entries=3 ..." -> key/value.
std::map<std::string, std::string> restored_line(const std::string& log) {
  std::map<std::string, std::string> kv;
  const auto at = log.find("RESTORED robot=");
  if (at == std::string::npos) return kv;
  std::istringstream in(log.substr(at, log.find('\n', at) - at));
  std::string tok;
  while (in >> tok)
    if (auto eq = tok.find('='); eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
  return kv;
}

long long active_wall_ms(const std::string& log) {
  std::smatch m;
  static const std::regex re("LIFECYCLE robot=[0-9]+ active wall_ms=([0-9]+)");
  return std::regex_search(log, m, re) ? std::stoll(m[1]) : -1;
}

void stop_and_check(int sig, SmallTeam& t, const tools::LaunchPlan::Robot& r, pid_t pid, const std::string& log,
                    Listener& team, long long* signalled_at) {
  // Mid-motion: the world sees the body moving on enabled drives.
  ASSERT_TRUE(wait_until(
      [&] {
        team.pump();
        const auto tr = read_trace(t.trace);
        // Well into the mission (some history and map), moving on enabled drives.
        return !tr.empty() && tr.back()["sim_s"].get<double>() >= 4.0 && moving(tr.back()) && wheels_enabled(tr.back());
      },
      150s))
      << "the manipulator never moved on its CAN drives\n" << slurp(log).substr(0, 6000);
  const auto before = read_trace(t.trace).back();
  *signalled_at = now_wall_ms();
  ::kill(pid, sig);
  ASSERT_TRUE(wait_until(
      [&] {
        team.pump();
        return !t.procs.running(pid);
      },
      20s))
      << slurp(log);
  EXPECT_EQ(t.procs.exit_code(pid), 0) << slurp(log);
  const long long exited_at = now_wall_ms();
  // The world goes on ticking: wait for its trace to pass the exit.
  ASSERT_TRUE(wait_until([&] { return read_trace(t.trace).back()["wall_ms"].get<long long>() > exited_at + 1500; }, 10s));
  const auto tr = read_trace(t.trace);
  const json* stopped = nullptr;
  for (const auto& l : tr) {
    if (l["wall_ms"].get<long long>() < *signalled_at) continue;
    bool still = !wheels_enabled(l);
    for (const auto& w : l["wheels"]) still = still && std::abs(w["vel"].get<double>()) < 1e-3;
    if (still) {
      stopped = &l;
      break;
    }
  }
  ASSERT_NE(stopped, nullptr) << "the wheels were never stopped after the signal; last: " << tr.back().dump();
  // The body coasts to a stop at its deceleration limit within a second, and stays.
  const json* still = nullptr;
  for (const auto& l : tr) {
    if (l["sim_s"].get<double>() < (*stopped)["sim_s"].get<double>()) continue;
    const bool at_rest = l["v"].get<double>() == 0.0 && l["omega"].get<double>() == 0.0;
    if (!still && at_rest) still = &l;
    if (still) {
      EXPECT_TRUE(at_rest) << "the body moved again after stopping: " << l.dump();
    }
  }
  ASSERT_NE(still, nullptr) << "the body never stopped; last: " << tr.back().dump();
  EXPECT_LE((*still)["sim_s"].get<double>() - (*stopped)["sim_s"].get<double>(), 1.0) << still->dump();
  // Quick-stopped by the daemon (a quick stop more than before, per wheel),
  // not by the drives' own heartbeat or command timeouts.
  EXPECT_GE(wheel_sum(*stopped, "quick_stops"), wheel_sum(before, "quick_stops") + 2) << stopped->dump();
  EXPECT_EQ(wheel_sum(*stopped, "hb_timeouts"), wheel_sum(before, "hb_timeouts")) << stopped->dump();
  EXPECT_EQ(wheel_sum(*stopped, "cmd_timeouts"), wheel_sum(before, "cmd_timeouts")) << stopped->dump();
  std::printf("[%s] wheels stopped %.2f sim s after the last moving tick (v %.3f m/s), drives %s (%s); body at rest "
              "%.2f sim s later\n",
              sig == SIGTERM ? "sigterm" : "sigint", (*stopped)["sim_s"].get<double>() - before["sim_s"].get<double>(),
              before["v"].get<double>(), (*stopped)["wheels"][0]["state"].get<std::string>().c_str(),
              (*stopped)["wheels"][0]["stop_reason"].get<std::string>().c_str(),
              (*still)["sim_s"].get<double>() - (*stopped)["sim_s"].get<double>());
  // The team was told: the idle state, then a clean leave.
  ASSERT_TRUE(wait_until(
      [&] {
        team.pump();
        for (const auto& [at, k] : team.events)
          if (at >= *signalled_at && k == onboard::TeammateEvent::Kind::Left) return true;
        return false;
      },
      10s))
      << "the team link never saw robot " << r.id << " leave";
  bool idle = false;
  for (const auto& [at, s] : team.states) idle |= at >= *signalled_at && s.mode == "idle";
  EXPECT_TRUE(idle) << "no idle state from robot " << r.id << " after the signal";
  for (const auto& [at, k] : team.events)
    EXPECT_FALSE(at >= *signalled_at && k == onboard::TeammateEvent::Kind::Lost) << "robot " << r.id << " lost, not left";
}

void run_case(int sig, int team_domain, int sim_domain) {
  SmallTeamOptions so;
  so.name = sig == SIGTERM ? "sigterm" : "sigint";
  so.team_domain = team_domain;
  so.sim_domain = sim_domain;
  SmallTeam t(so);
  const auto& r = t.robot("manipulator");
  std::string err;
  ASSERT_TRUE(t.start_world(&err)) << err;
  const std::string log1 = t.dir + "/daemon1.log", log2 = t.dir + "/daemon2.log";
  pid_t pid = t.start_robot(r, log1, &err);
  ASSERT_GT(pid, 0) << err;
  ASSERT_TRUE(wait_until([&] { return t.world_running(); }, 120s)) << slurp(t.plan.world_log) << slurp(log1);
  drivers::SteadyClock clock;
  Listener team;
  team.robot = r.id;
  team.link = tools::open_operator_link({t.opt.team_domain, t.plan.cyclonedds, t.opt.team_file}, tools::kOperatorId, clock);
  ASSERT_EQ(tools::send_mission(*team.link, t.plan.instruction, t.plan.leader, 1, 30s), 1);

  long long signalled = 0;
  stop_and_check(sig, t, r, pid, log1, team, &signalled);
  if (::testing::Test::HasFatalFailure()) return;

  // What the state directory holds.
  const std::string sd = t.state_dir(r);
  const json h1 = json::parse(slurp(sd + "/history.json"))["history"];
  const std::string map1 = slurp(sd + "/map.bin");
  std::printf("[state] saved: steps %d, %zu entries, %zu found, map %d known of %zu cells\n", h1["steps"].get<int>(),
              h1["entries"].size(), h1["found"].size(), h1["map"]["known"].get<int>(), map1.size());
  EXPECT_EQ(h1["starts"], 1);
  EXPECT_GT(h1["steps"].get<int>(), 0);
  EXPECT_FALSE(h1["entries"].empty()) << h1.dump();
  EXPECT_GT(h1["map"]["known"].get<int>(), 100) << h1.dump();
  EXPECT_EQ(map1.size(), static_cast<size_t>(h1["map"]["width"].get<int>() * h1["map"]["height"].get<int>()));
  EXPECT_EQ(h1["map"]["fnv1a"], fnv1a(map1));

  // Restart: the agent continues from it; the drives stay disabled until active.
  const long long restarted = now_wall_ms();
  pid = t.start_robot(r, log2, &err);
  ASSERT_GT(pid, 0) << err;
  ASSERT_TRUE(wait_until([&] { return active_wall_ms(slurp(log2)) > 0; }, 60s)) << slurp(log2);
  const auto kv = restored_line(slurp(log2));
  ASSERT_FALSE(kv.empty()) << slurp(log2);
  EXPECT_EQ(kv.at("steps"), std::to_string(h1["steps"].get<int>()));
  EXPECT_EQ(kv.at("entries"), std::to_string(h1["entries"].size()));
  EXPECT_EQ(kv.at("found"), std::to_string(h1["found"].size()));
  EXPECT_EQ(kv.at("map_known"), std::to_string(h1["map"]["known"].get<int>()));
  EXPECT_EQ(kv.at("map_fnv1a"), fnv1a(map1)) << "the restarted agent's map is not the saved one";
  const long long active = active_wall_ms(slurp(log2));
  int before_active = 0;
  for (const auto& l : read_trace(t.trace)) {
    const long long w = l["wall_ms"].get<long long>();
    if (w < restarted || w >= active) continue;
    ++before_active;
    EXPECT_FALSE(wheels_enabled(l)) << "drives enabled before the daemon was active: " << l.dump();
  }
  EXPECT_GT(before_active, 0) << "no world tick between the restart and the activation";
  // Active again: the mission (transient-local from the test's link) resumes on re-enabled drives.
  stop_and_check(sig, t, r, pid, log2, team, &signalled);
  if (::testing::Test::HasFatalFailure()) return;
  const json h2 = json::parse(slurp(sd + "/history.json"))["history"];
  EXPECT_EQ(h2["starts"], 2);
  EXPECT_GT(h2["steps"].get<int>(), h1["steps"].get<int>()) << "the step counter restarted";
  EXPECT_GE(h2["map"]["known"].get<int>(), h1["map"]["known"].get<int>());
  std::printf("[state] after the restart: steps %d -> %d, map known %d -> %d\n", h1["steps"].get<int>(),
              h2["steps"].get<int>(), h1["map"]["known"].get<int>(), h2["map"]["known"].get<int>());
}

TEST(DaemonSignals, SigtermStopsWheelsTellsTeamAndStateIsRestored) { run_case(SIGTERM, 50, 51); }
TEST(DaemonSignals, SigintStopsWheelsTellsTeamAndStateIsRestored) { run_case(SIGINT, 52, 53); }

}  // namespace
}  // namespace dvlc::test
