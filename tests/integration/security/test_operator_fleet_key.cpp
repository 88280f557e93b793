// The operator's tools against an authenticated team over Cyclone DDS: a
// dvlc-world and two dvlcd (a drone, the leader, and a manipulator) whose team
// file names a fleet key, all started by the test. `dvlc mission` with a wrong
// key and without a key: each daemon rejects the mission and counts it
// (bad_mac, unsigned) and does not start; with the right key (--fleet-key)
// both take it. `dvlc status` with the key (the team file's) shows both robots
// with the mode their agents report; with a wrong key it shows none. A key
// file that others can read is refused by both tools, and the key is in no
// log or output.
#include <gtest/gtest.h>

#include "tests/integration/security/auth_log.hpp"

#include <random>
#include <set>

#include "tests/integration/multiprocess/daemon_team_fixture.hpp"

namespace dvlc::test {
namespace {

using dvlc::testing::auth_counter;

std::string random_hex_key() {
  std::random_device rd;
  std::string k;
  for (int i = 0; i < 64; ++i) k += "0123456789abcdef"[rd() % 16];
  return k;
}

void write_key(const std::string& file, const std::string& hex, fs::perms perms) {
  std::ofstream(file) << hex << "\n";
  fs::permissions(file, perms, fs::perm_options::replace);
}

struct Row {
  std::string mode, link;
  int steps = -1;
  double age = -1;
};

// status_command.cpp's table: robot mode target steps "last msg" link.
std::map<int, Row> parse_table(const std::string& text) {
  std::map<int, Row> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    std::istringstream ls(line);
    std::vector<std::string> t;
    for (std::string w; ls >> w;) t.push_back(w);
    if (t.size() < 6 || t[0].find_first_not_of("0123456789") != std::string::npos) continue;
    size_t i = t[2] == "-" ? 3 : 4;  // target "-" or "(x, y)"
    Row r;
    r.mode = t[1];
    r.steps = std::stoi(t.at(i++));
    if (t.at(i) == "never") ++i;
    else r.age = std::stod(t.at(i)), i += 2;
    r.link = t.at(i);
    rows[std::stoi(t[0])] = r;
  }
  return rows;
}

struct Tool {
  int exit_code = -1;
  std::string out;
};

Tool run_dvlc(SmallTeam& t, const std::string& name, std::vector<std::string> args) {
  std::vector<std::string> argv{std::string(DVLC_BIN_DIR) + "/dvlc"};
  argv.insert(argv.end(), args.begin(), args.end());
  const std::string out = t.dir + "/" + name + ".out";
  std::string err;
  const pid_t pid = t.procs.spawn(name, argv, out, &err);
  EXPECT_GT(pid, 0) << err;
  EXPECT_TRUE(wait_until([&] { return !t.procs.running(pid); }, 60s)) << name;
  return {t.procs.exit_code(pid), slurp(out)};
}

TEST(OperatorFleetKey, MissionAndStatusSealAndVerifyOnAnAuthenticatedTeam) {
  SmallTeamOptions so;
  so.name = "operator_key";
  so.team_domain = 88;
  so.sim_domain = 89;
  so.with_drone = true;
  so.drive_trace = false;
  so.instruction = "Find the wheelchair.";  // none in the building: the team keeps exploring
  SmallTeam t(so);
  const std::string key = random_hex_key(), wrong = random_hex_key();
  const auto owner_rw = fs::perms::owner_read | fs::perms::owner_write;
  write_key(t.dir + "/config/fleet.key", key, owner_rw);
  write_key(t.dir + "/wrong.key", wrong, owner_rw);
  // The daemons' team file names the key (relative to it); the operator's copy does not.
  std::ofstream(t.dir + "/config/team.yaml") << "fleet_key_file: fleet.key\n" << SmallTeam::team_yaml(true);
  const std::string op_team = t.dir + "/operator_team.yaml";
  std::ofstream(op_team) << SmallTeam::team_yaml(true);
  const std::vector<std::string> link{"--team-domain", std::to_string(so.team_domain), "--cyclonedds", t.plan.cyclonedds};
  auto with = [&](std::vector<std::string> a, const std::vector<std::string>& b) {
    a.insert(a.end(), b.begin(), b.end());
    a.insert(a.end(), link.begin(), link.end());
    return a;
  };

  std::string err;
  ASSERT_TRUE(t.start_world(&err)) << err;
  for (const auto& r : t.plan.robots) ASSERT_GT(t.start_robot(r, r.log, &err), 0) << err;
  ASSERT_TRUE(wait_until([&] { return t.world_running(); }, 120s)) << slurp(t.plan.world_log);
  for (const auto& r : t.plan.robots)
    ASSERT_NE(slurp(r.log).find("team messages authenticated"), std::string::npos) << slurp(r.log);
  auto every_log = [&](const std::function<bool(const std::string&)>& pred) {
    for (const auto& r : t.plan.robots)
      if (!pred(slurp(r.log))) return false;
    return true;
  };
  auto took_mission = [](const std::string& log) { return log.find("mission from the operator") != std::string::npos; };

  // A wrong key: sealed, but not with the team's key. Rejected (bad MAC), counted, not taken.
  const Tool w = run_dvlc(t, "mission_wrong_key",
                          with({"mission", so.instruction, "--wait", "6"}, {"--team", op_team, "--fleet-key", t.dir + "/wrong.key"}));
  EXPECT_EQ(w.exit_code, 1) << w.out;
  EXPECT_NE(w.out.find("wrong fleet key?"), std::string::npos) << w.out;
  ASSERT_TRUE(wait_until([&] { return every_log([](const std::string& l) { return auth_counter(l, "bad_mac") >= 1; }); }, 20s))
      << slurp(t.plan.robots[0].log);
  // No key: a plain mission. Rejected (unsigned), counted, not taken.
  const Tool n = run_dvlc(t, "mission_no_key", with({"mission", so.instruction, "--wait", "15"}, {"--team", op_team}));
  EXPECT_EQ(n.exit_code, 0) << n.out;  // sent to both; the tool says the team seals its messages
  EXPECT_NE(n.out.find("the team seals its messages"), std::string::npos) << n.out;
  ASSERT_TRUE(wait_until([&] { return every_log([](const std::string& l) { return auth_counter(l, "unsigned") >= 1; }); }, 20s))
      << slurp(t.plan.robots[0].log);
  std::this_thread::sleep_for(1s);
  for (const auto& r : t.plan.robots) EXPECT_FALSE(took_mission(slurp(r.log))) << r.name << " took a rejected mission";

  // The right key: both robots take the mission.
  const Tool g = run_dvlc(t, "mission_key",
                          with({"mission", so.instruction, "--wait", "15"}, {"--team", op_team, "--fleet-key", t.dir + "/config/fleet.key"}));
  EXPECT_EQ(g.exit_code, 0) << g.out;
  EXPECT_NE(g.out.find("sent to 2 of 2 robots"), std::string::npos) << g.out;
  EXPECT_NE(g.out.find("team messages authenticated (fleet key"), std::string::npos) << g.out;
  ASSERT_TRUE(wait_until([&] { return every_log(took_mission); }, 20s)) << slurp(t.plan.robots[0].log);
  for (const auto& r : t.plan.robots) {
    const std::string log = slurp(r.log);
    EXPECT_NE(log.find("mission from the operator: \"" + so.instruction + "\""), std::string::npos) << log;
    EXPECT_EQ(auth_counter(log, "bad_mac"), 1) << r.name;
    EXPECT_EQ(auth_counter(log, "unsigned"), 1) << r.name;
    EXPECT_EQ(auth_counter(log, "wrong_sender"), 0) << r.name << ": the operator's id is accepted";
    EXPECT_EQ(auth_counter(log, "stale"), 0) << r.name << ": sealed at the team's clock";
  }
  std::this_thread::sleep_for(8s);  // allocation done, exploring

  // Status with the team file's key: a row per robot with what its agent reports.
  const Tool s = run_dvlc(t, "status_key", with({"status", "--once", "3"}, {"--team", t.opt.team_file}));
  std::printf("%s", s.out.c_str());
  EXPECT_EQ(s.exit_code, 0) << s.out;
  const auto rows = parse_table(s.out);
  const std::set<std::string> modes{"explore", "execute", "request", "assist", "idle", "done"};
  for (int id : {0, 2}) {
    ASSERT_TRUE(rows.count(id)) << s.out;
    const Row& r = rows.at(id);
    EXPECT_TRUE(modes.count(r.mode)) << "robot " << id << " mode " << r.mode;
    EXPECT_GT(r.steps, 0) << "robot " << id;
    EXPECT_GE(r.age, 0) << "robot " << id;
    EXPECT_LT(r.age, 3.0) << "robot " << id;
    EXPECT_EQ(r.link, "alive") << "robot " << id;
  }
  EXPECT_NE(s.out.find("team messages authenticated (fleet key"), std::string::npos) << s.out;
  // Status with a wrong key: nothing it reads passes, so no row has a mode.
  const Tool sw = run_dvlc(t, "status_wrong_key",
                           with({"status", "--once", "3"}, {"--team", op_team, "--fleet-key", t.dir + "/wrong.key"}));
  EXPECT_EQ(sw.exit_code, 1) << sw.out;
  for (const auto& [id, r] : parse_table(sw.out)) EXPECT_EQ(r.mode, "?") << sw.out;
  EXPECT_NE(sw.out.find("wrong fleet key?"), std::string::npos) << sw.out;

  for (const std::string& f : {t.plan.robots[0].log, t.plan.robots[1].log, t.plan.world_log}) {
    EXPECT_EQ(slurp(f).find(key), std::string::npos) << "the key is in " << f;
  }
  for (const Tool* o : {&w, &n, &g, &s, &sw}) {
    EXPECT_EQ(o->out.find(key), std::string::npos) << "the key is in a tool's output";
    EXPECT_EQ(o->out.find(wrong), std::string::npos) << "the wrong key is in a tool's output";
  }
}

// The tools read the key with the daemons' check: a key file group or others
// can read is refused (before any DDS), saying why and not showing the key.
TEST(OperatorFleetKey, ToolsRefuseAKeyFileOthersCanRead) {
  const std::string dir = (fs::temp_directory_path() / fmt::format("dvlc_operator_loose_key_{}", getpid())).string();
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string key = random_hex_key();
  write_key(dir + "/fleet.key", key, fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read);
  std::ofstream(dir + "/team.yaml") << SmallTeam::team_yaml(true);
  tools::ProcessGroup procs;
  for (const std::vector<std::string>& cmd :
       {std::vector<std::string>{"mission", "Find the clock.", "--wait", "1"}, {"status", "--once", "1"}}) {
    std::vector<std::string> argv{std::string(DVLC_BIN_DIR) + "/dvlc"};
    argv.insert(argv.end(), cmd.begin(), cmd.end());
    for (const char* a : {"--team-domain", "90", "--team"}) argv.push_back(a);
    argv.push_back(dir + "/team.yaml");
    argv.push_back("--fleet-key");
    argv.push_back(dir + "/fleet.key");
    const std::string out = dir + "/" + cmd[0] + ".out";
    std::string err;
    const pid_t pid = procs.spawn(cmd[0], argv, out, &err);
    ASSERT_GT(pid, 0) << err;
    ASSERT_TRUE(wait_until([&] { return !procs.running(pid); }, 30s));
    const std::string text = slurp(out);
    EXPECT_EQ(procs.exit_code(pid), 2) << text;
    EXPECT_NE(text.find("has group/other permissions (mode 0640): chmod 600"), std::string::npos) << text;
    EXPECT_EQ(text.find(key), std::string::npos) << "the key is shown";
  }
  if (!HasFailure()) fs::remove_all(dir);
}

}  // namespace
}  // namespace dvlc::test
