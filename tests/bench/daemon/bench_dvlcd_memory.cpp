// dvlcd's resident memory over a 2-hour sim mission run fast (issue 8): the
// home building with a drone (leader) and the manipulator (CAN drives), the
// world unpaced, an instruction that can never be finished (no wheelchair in
// home), so the team explores, assists and idles for the whole budget.
// VmRSS of each daemon from /proc/PID/status at the start and every
// DVLC_MEM_SAMPLE_S sim seconds (default 600); prints start / end / max and
// the growth. Fails when a daemon grows by more than DVLC_MEM_MAX_GROWTH_MB
// (default 16) between the first sample after warm-up (sim 600 s) and the end.
//   ctest -R DvlcdMemory -V                 (label bench: not in make test)
//   DVLC_MEM_SIM_S=1800 build/bin/bench_dvlcd_memory   (a shorter run)
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <regex>

#include "drivers/can/steady_clock.hpp"
#include "tests/integration/multiprocess/daemon_team_fixture.hpp"
#include "tools/dvlc/operator_link.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::test {
namespace {

double env_or(const char* name, double dflt) {
  const char* v = std::getenv(name);
  return v && *v ? std::atof(v) : dflt;
}

long vm_rss_kb(pid_t pid) {
  std::ifstream in(fmt::format("/proc/{}/status", pid));
  std::string line;
  while (std::getline(in, line))
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  return -1;
}

// The last "sim  123.4/" of the world's progress line.
double world_sim_s(const std::string& log) {
  static const std::regex re("sim +([0-9.]+)/");
  double t = -1;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), re); it != std::sregex_iterator(); ++it)
    t = std::stod((*it)[1]);
  return t;
}

std::string home_without_drone1(const std::string& instruction, double budget_s) {
  YAML::Node sc = YAML::LoadFile(DVLC_SOURCE_DIR "/config/scenarios/home.yaml");
  YAML::Node robots(YAML::NodeType::Sequence);
  for (const auto& r : sc["robots"])
    if (r["id"].as<int>() != 1) robots.push_back(r);
  sc["robots"] = robots;
  sc["mission"]["instruction"] = instruction;
  sc["mission"]["budget_s"] = budget_s;
  YAML::Emitter out;
  out << sc;
  return out.c_str();
}

// "found 3 r0:explore/41 r2:idle/17" of the last progress line: what the team is doing.
std::string world_team(const std::string& log) {
  const auto at = log.rfind("found ");
  if (at == std::string::npos) return "";
  std::string s = log.substr(at, log.find_first_of("\r\n", at) - at);
  while (!s.empty() && s.back() == ' ') s.pop_back();
  return s;
}

TEST(DvlcdMemory, BoundedOverATwoHourSimMission) {
  const double sim_total = env_or("DVLC_MEM_SIM_S", 7200);
  const double sample_s = env_or("DVLC_MEM_SAMPLE_S", 600);
  const double max_growth_mb = env_or("DVLC_MEM_MAX_GROWTH_MB", 16);
  SmallTeamOptions so;
  so.name = "memory";
  so.team_domain = 56;
  so.sim_domain = 57;
  so.with_drone = true;
  so.speed = 0;
  so.budget_s = sim_total;
  so.drive_trace = false;
  so.world_progress = true;
  so.instruction = "Find the wheelchair.";
  so.scenario_text = home_without_drone1(so.instruction, sim_total);
  SmallTeam t(so);
  std::string err;
  ASSERT_TRUE(t.start_world(&err)) << err;
  for (const auto& r : t.plan.robots) ASSERT_GT(t.start_robot(r, r.log, &err), 0) << err;
  ASSERT_TRUE(wait_until([&] { return t.world_running(); }, 120s)) << slurp(t.plan.world_log);
  {
    drivers::SteadyClock clock;
    auto link = tools::open_operator_link({t.opt.team_domain, t.plan.cyclonedds, t.opt.team_file}, tools::kOperatorId, clock);
    ASSERT_EQ(tools::send_mission(*link, t.plan.instruction, t.plan.leader, 2, 30s), 2);
    std::this_thread::sleep_for(2s);
  }
  struct Sample {
    double sim_s, wall_s;
    std::map<int, long> rss_kb;
  };
  std::vector<Sample> samples;
  const auto wall0 = std::chrono::steady_clock::now();
  auto take = [&](double sim) {
    Sample s{sim, std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count(), {}};
    for (const auto& [id, pid] : t.daemons) s.rss_kb[id] = vm_rss_kb(pid);
    samples.push_back(s);
    std::string row = fmt::format("[memory] sim {:7.1f} s  wall {:6.1f} s", s.sim_s, s.wall_s);
    for (const auto& [id, kb] : s.rss_kb) row += fmt::format("  robot {} VmRSS {:7.1f} MB", id, kb / 1024.0);
    row += "  (" + world_team(slurp(t.plan.world_log)) + ")";
    std::printf("%s\n", row.c_str());
    std::fflush(stdout);
  };
  take(std::max(0.0, world_sim_s(slurp(t.plan.world_log))));
  double next = sample_s;
  while (t.procs.running(t.world)) {
    const double sim = world_sim_s(slurp(t.plan.world_log));
    if (sim >= next) {
      take(sim);
      next += sample_s;
    }
    for (const auto& [id, pid] : t.daemons) ASSERT_TRUE(t.procs.running(pid)) << "robot " << id << " died\n" << slurp(t.plan.world_log);
    std::this_thread::sleep_for(1s);
  }
  take(sim_total);  // the daemons after the world ended (still up, final status sent)
  const std::string world_log = slurp(t.plan.world_log);
  EXPECT_NE(world_log.find("mission over (budget)"), std::string::npos) << world_log.substr(world_log.size() > 3000 ? world_log.size() - 3000 : 0);
  ASSERT_GE(samples.size(), 3u);
  for (const auto& [id, pid] : t.daemons) {
    long mx = 0, warm = -1;
    for (const auto& s : samples) {
      mx = std::max(mx, s.rss_kb.at(id));
      if (warm < 0 && s.sim_s >= std::min(600.0, sim_total / 2)) warm = s.rss_kb.at(id);
    }
    const long start = samples.front().rss_kb.at(id), end = samples.back().rss_kb.at(id);
    std::printf("[memory] robot %d: start %.1f MB, after warm-up %.1f MB, end %.1f MB, max %.1f MB; growth %.1f MB from "
                "the start, %.1f MB after warm-up, over %.0f sim s (%.0f s wall)\n",
                id, start / 1024.0, warm / 1024.0, end / 1024.0, mx / 1024.0, (end - start) / 1024.0, (end - warm) / 1024.0,
                sim_total, samples.back().wall_s);
    EXPECT_LT((end - warm) / 1024.0, max_growth_mb) << "robot " << id;
  }
}

}  // namespace
}  // namespace dvlc::test
