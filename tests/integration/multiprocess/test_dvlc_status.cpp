// `dvlc status --once S` on a running team: dvlc-world, a drone's and a
// manipulator's dvlcd over Cyclone DDS on loopback. One row per robot with a
// mode the agent reports, its steps, a recent last message and link "alive";
// after the drone's daemon is killed its row says LOST.
#include <gtest/gtest.h>
#include <signal.h>

#include "drivers/can/steady_clock.hpp"
#include "tests/integration/multiprocess/daemon_team_fixture.hpp"
#include "tools/dvlc/operator_link.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::test {
namespace {

struct Row {
  std::string mode, target, age, link;
  int steps = -1;
};

// The table of status_command.cpp: robot mode target steps "last msg" link.
std::map<int, Row> parse_table(const std::string& text) {
  std::map<int, Row> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream ls(line);
    std::vector<std::string> tok;
    for (std::string w; ls >> w;) tok.push_back(w);
    if (tok.size() < 6 || tok[0].find_first_not_of("0123456789") != std::string::npos) continue;
    // target is "-" or "(x, y)" (two tokens); age "never" or "1.2 s".
    size_t i = 2;
    Row r;
    r.mode = tok[1];
    r.target = tok[i] == "-" ? tok[i++] : tok[i] + " " + tok[i + 1];
    if (r.target != "-") i += 2;
    r.steps = std::stoi(tok.at(i++));
    r.age = tok.at(i) == "never" ? tok.at(i++) : tok.at(i++);
    if (r.age != "never") ++i;  // the "s"
    r.link = tok.at(i);
    rows[std::stoi(tok[0])] = r;
  }
  return rows;
}

std::string run_status(SmallTeam& t, const std::string& out) {
  const std::vector<std::string> argv = {std::string(DVLC_BIN_DIR) + "/dvlc", "status", "--once", "3", "--team-domain",
                                         std::to_string(t.opt.team_domain), "--cyclonedds", t.plan.cyclonedds,
                                         "--team", t.opt.team_file};
  std::string err;
  const pid_t pid = t.procs.spawn("dvlc status", argv, out, &err);
  EXPECT_GT(pid, 0) << err;
  EXPECT_TRUE(wait_until([&] { return !t.procs.running(pid); }, 30s));
  EXPECT_EQ(t.procs.exit_code(pid), 0) << slurp(out);
  return slurp(out);
}

TEST(DvlcStatus, OnceShowsARowPerRobotWithModeAndRecentMessage) {
  SmallTeamOptions so;
  so.name = "status";
  so.team_domain = 54;
  so.sim_domain = 55;
  so.with_drone = true;
  so.drive_trace = false;
  so.instruction = "Find the wheelchair.";  // none in the building: the team keeps exploring
  SmallTeam t(so);
  std::string err;
  ASSERT_TRUE(t.start_world(&err)) << err;
  for (const auto& r : t.plan.robots) ASSERT_GT(t.start_robot(r, r.log, &err), 0) << err;
  ASSERT_TRUE(wait_until([&] { return t.world_running(); }, 120s)) << slurp(t.plan.world_log);
  {
    drivers::SteadyClock clock;
    auto link = tools::open_operator_link({t.opt.team_domain, t.plan.cyclonedds, t.opt.team_file}, tools::kOperatorId, clock);
    ASSERT_EQ(tools::send_mission(*link, t.plan.instruction, t.plan.leader, 2, 30s), 2);
    std::this_thread::sleep_for(8s);  // allocation done, exploring; the link delivers before it goes
  }
  const std::string text = run_status(t, t.dir + "/status1.out");
  std::printf("%s", text.c_str());
  const auto rows = parse_table(text);
  ASSERT_EQ(rows.size(), 2u) << text;
  const std::set<std::string> modes{"explore", "execute", "request", "assist", "idle", "done"};
  for (int id : {0, 2}) {
    ASSERT_TRUE(rows.count(id)) << text;
    const Row& r = rows.at(id);
    EXPECT_TRUE(modes.count(r.mode)) << "robot " << id << " mode " << r.mode;
    EXPECT_GT(r.steps, 0) << "robot " << id;
    ASSERT_NE(r.age, "never") << "robot " << id;
    EXPECT_LT(std::stod(r.age), 3.0) << "robot " << id;
    EXPECT_EQ(r.link, "alive") << "robot " << id;
  }
  // The drone's daemon dies: its row says so.
  ::kill(t.daemons[0], SIGKILL);
  ASSERT_TRUE(wait_until([&] { return !t.procs.running(t.daemons[0]); }, 5s));
  const std::string text2 = run_status(t, t.dir + "/status2.out");
  std::printf("%s", text2.c_str());
  const auto rows2 = parse_table(text2);
  ASSERT_TRUE(rows2.count(0) && rows2.count(2)) << text2;
  EXPECT_NE(rows2.at(0).link, "alive") << text2;
  EXPECT_EQ(rows2.at(2).link, "alive") << text2;
  EXPECT_LT(std::stod(rows2.at(2).age), 3.0) << text2;
}

}  // namespace
}  // namespace dvlc::test
