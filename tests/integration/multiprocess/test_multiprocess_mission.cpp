// The team as separate processes: dvlc-world plus one dvlcd per robot, the
// team link and the simulator link over Cyclone DDS.
//  - home through `dvlc launch` on loopback: report.json success, bytes_sent
//    per robot, team bandwidth under 20 kB/s per robot, no process left;
//  - a drone's daemon SIGKILLed mid-mission: the other daemons report it lost
//    within 3 s (measured from their logs), the mission still succeeds, and
//    the restarted daemon rejoins and catches up (mission and allocation from
//    the transient-local topics, not re-sent by anyone);
//  - home across network namespaces (one per robot, one for the world, veth
//    pairs to a bridge), root only.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <thread>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "drivers/can/steady_clock.hpp"
#include "tools/dvlc/launch_plan.hpp"
#include "tools/dvlc/operator_link.hpp"
#include "tools/dvlc/process_group.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::tools {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;
using namespace std::chrono_literals;

// Generous for a loaded 2-core machine; each mission is well under it.
constexpr double kSpeed = 3.0;
constexpr double kBudgetS = 400;
constexpr double kMaxTeamBytesPerS = 20000;

long long wall_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

std::string read_file(const std::string& f) {
  std::ifstream in(f);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool wait_for(const std::function<bool()>& pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(100ms);
  }
  return pred();
}

// "TEAMMATE robot=R event=E wall_ms=T" lines of a daemon log.
std::vector<long long> teammate_events(const std::string& log, int robot, const std::string& event) {
  std::vector<long long> out;
  const std::regex re(fmt::format("TEAMMATE robot={} event={} wall_ms=([0-9]+)", robot, event));
  const std::string text = read_file(log);
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back(std::stoll((*it)[1]));
  return out;
}

// Processes whose command line mentions `needle` (the test's own folder).
std::vector<std::string> processes_mentioning(const std::string& needle) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string pid = e.path().filename().string();
    if (pid.find_first_not_of("0123456789") != std::string::npos || std::stoi(pid) == getpid()) continue;
    std::string cmd = read_file((e.path() / "cmdline").string());
    std::replace(cmd.begin(), cmd.end(), '\0', ' ');
    if (cmd.find(needle) != std::string::npos) out.push_back(pid + ": " + cmd);
  }
  return out;
}

std::string fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / fmt::format("dvlc_mp_{}_{}", name, getpid());
  fs::remove_all(d);
  fs::create_directories(d);
  return d.string();
}

// A failed run keeps its logs (world.log, one log per daemon, report.json).
void remove_unless_failed(const std::string& dir) {
  if (::testing::Test::HasFailure()) {
    std::printf("[kept] logs of the failed run in %s\n", dir.c_str());
    return;
  }
  fs::remove_all(dir);
}

void print_bandwidth(const json& r) {
  const double sim_s = r.value("sim_time_s", 1.0);
  for (const auto& [id, b] : r["bytes_sent"].items())
    std::printf("[bandwidth] robot %s: %llu team bytes over %.1f sim s = %.0f B/s (target < %.0f)\n", id.c_str(),
                static_cast<unsigned long long>(b.get<uint64_t>()), sim_s, b.get<double>() / sim_s, kMaxTeamBytesPerS);
}

// The world's timeline without the mode changes: what was found, reported,
// opened, lost and terminated, by whom and when.
std::string timeline_text(const json& r) {
  std::string out;
  if (!r.contains("timeline")) return out;
  for (const auto& e : r["timeline"])
    out += fmt::format("  t={} robot {} {} '{}' at {}\n", e.value("t", 0.0), e.value("robot", -1), e.value("event", "?"),
                       e.value("detail", ""), e.contains("position") ? e["position"].dump() : "");
  return out;
}

void expect_report_ok(const json& r, size_t robots) {
  EXPECT_TRUE(r.value("success", false)) << "missing " << r.value("missing", json::array()).dump() << ", failure stage "
                                         << r.value("failure_stage", "?") << "\n"
                                         << timeline_text(r) << r.dump(2).substr(0, 2000);
  ASSERT_TRUE(r.contains("bytes_sent"));
  EXPECT_EQ(r["bytes_sent"].size(), robots);
  const double sim_s = r.value("sim_time_s", 1.0);
  for (const auto& [id, b] : r["bytes_sent"].items()) {
    EXPECT_GT(b.get<uint64_t>(), 0u) << "robot " << id;
    EXPECT_LT(b.get<double>() / sim_s, kMaxTeamBytesPerS) << "robot " << id;
  }
  // Per robot and topic, both ways: every robot heard its teammates' states.
  ASSERT_TRUE(r.contains("robot_status"));
  for (const auto& [id, st] : r["robot_status"].items()) {
    ASSERT_TRUE(st.contains("bytes_received_by_topic")) << "robot " << id;
    EXPECT_GT(st["bytes_received_by_topic"].value("dvlc_state", uint64_t{0}), 0u) << "robot " << id;
    EXPECT_GT(st["bytes_sent_by_topic"].value("dvlc_state", uint64_t{0}), 0u) << "robot " << id;
  }
  print_bandwidth(r);
}

TEST(MultiprocessMission, HomeAsFourProcessesOnLoopback) {
  const std::string out = fresh_dir("launch");
  const std::string log = out + "/launch.out";
  const std::vector<std::string> argv = {std::string(DVLC_BIN_DIR) + "/dvlc", "launch", "--scenario", "home", "--out", out,
                                         "--speed", fmt::format("{}", kSpeed), "--budget", fmt::format("{}", kBudgetS),
                                         "--team-domain", "40", "--sim-domain", "41"};
  const auto t0 = std::chrono::steady_clock::now();
  ProcessGroup p;
  std::string err;
  const pid_t pid = p.spawn("dvlc launch", argv, log, &err);
  ASSERT_GT(pid, 0) << err;
  ASSERT_TRUE(wait_for([&] { return !p.running(pid); }, 280s)) << read_file(log);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s", read_file(log).c_str());
  EXPECT_EQ(p.exit_code(pid), 0) << read_file(out + "/world.log");
  ASSERT_TRUE(fs::exists(out + "/report.json")) << read_file(out + "/world.log");
  const json r = json::parse(read_file(out + "/report.json"));
  std::printf("[mission] home: success %d, completion %s sim s, %.1f s wall for launch\n", r.value("success", false),
              r["completion_time_s"].dump().c_str(), wall);
  expect_report_ok(r, 3);
  EXPECT_EQ(r.value("mode", ""), "multiprocess");
  // Nothing left behind: no process mentions the run's folder.
  EXPECT_TRUE(wait_for([&] { return processes_mentioning(out).empty(); }, 5s));
  for (const auto& s : processes_mentioning(out)) ADD_FAILURE() << "left running: " << s;
  remove_unless_failed(out);
}

// Starts the plan's processes (optionally each through a command prefix).
struct Team {
  LaunchPlan plan;
  ProcessGroup procs;
  pid_t world = -1;
  std::map<int, pid_t> daemons;
  std::map<int, std::vector<std::string>> prefix;  // robot id (-1 = world) -> argv prefix

  std::vector<std::string> with_prefix(int who, std::vector<std::string> argv) {
    auto it = prefix.find(who);
    if (it == prefix.end()) return argv;
    auto v = it->second;
    v.insert(v.end(), argv.begin(), argv.end());
    return v;
  }
  void start_world() {
    std::string err;
    world = procs.spawn("world", with_prefix(-1, plan.world_argv), plan.world_log, &err);
    ASSERT_GT(world, 0) << err;
  }
  void start_robot(const LaunchPlan::Robot& r) {
    std::string err;
    const pid_t pid = procs.spawn(r.name, with_prefix(r.id, r.argv), r.log, &err);
    ASSERT_GT(pid, 0) << err;
    daemons[r.id] = pid;
  }
  bool world_running() { return read_file(plan.world_log).find("dvlc-world: running") != std::string::npos; }
};

void send_mission_now(const LaunchOptions& o, const LaunchPlan& plan, const std::vector<std::string>& prefix = {}) {
  if (prefix.empty()) {
    drivers::SteadyClock clock;
    auto link = open_operator_link({o.team_domain, plan.cyclonedds, ""}, kOperatorId, clock);
    const int n = send_mission(*link, plan.instruction, plan.leader, static_cast<int>(plan.robots.size()), 30s);
    EXPECT_EQ(n, static_cast<int>(plan.robots.size()));
    std::this_thread::sleep_for(2s);  // reliable delivery before the operator's writer goes
    return;
  }
  // In a namespace: `dvlc mission` there.
  std::vector<std::string> argv = prefix;
  for (const auto& a : {std::string(DVLC_BIN_DIR) + "/dvlc", std::string("mission"), std::string("--team-domain"),
                        std::to_string(o.team_domain), std::string("--cyclonedds"), plan.cyclonedds, std::string("--wait"),
                        std::string("30"), plan.instruction})
    argv.push_back(a);
  ProcessGroup p;
  std::string err;
  const pid_t pid = p.spawn("dvlc mission", argv, o.out_dir + "/mission.out", &err);
  ASSERT_GT(pid, 0) << err;
  ASSERT_TRUE(wait_for([&] { return !p.running(pid); }, 60s));
  EXPECT_EQ(p.exit_code(pid), 0) << read_file(o.out_dir + "/mission.out");
}

TEST(MultiprocessMission, KilledDroneIsNoticedWithin3sAndRejoinsAfterRestart) {
  LaunchOptions o;
  o.scenario = "home";
  o.out_dir = fresh_dir("kill");
  o.speed = kSpeed;
  o.budget_s = kBudgetS;
  o.team_domain = 42;
  o.sim_domain = 43;
  o.bin_dir = DVLC_BIN_DIR;
  Team t;
  t.plan = make_launch_plan(o);
  t.start_world();
  for (const auto& r : t.plan.robots) t.start_robot(r);
  ASSERT_TRUE(wait_for([&] { return t.world_running(); }, 120s)) << read_file(t.plan.world_log);
  send_mission_now(o, t.plan);

  const LaunchPlan::Robot* victim = nullptr;
  for (const auto& r : t.plan.robots)
    if (r.name.rfind("drone", 0) == 0 && r.id != t.plan.leader) victim = &r;
  ASSERT_NE(victim, nullptr);
  std::this_thread::sleep_for(6s);  // mid-mission: allocation done, exploring
  ASSERT_TRUE(t.procs.running(t.world)) << "the mission ended before the kill";
  const long long killed_at = wall_ms();
  kill(t.daemons[victim->id], SIGKILL);
  ASSERT_TRUE(wait_for([&] { return !t.procs.running(t.daemons[victim->id]); }, 5s));
  // Every other daemon reports it lost.
  for (const auto& r : t.plan.robots) {
    if (r.id == victim->id) continue;
    std::vector<long long> lost;
    ASSERT_TRUE(wait_for([&] { return !(lost = teammate_events(r.log, victim->id, "lost")).empty(); }, 10s))
        << r.name << " never reported robot " << victim->id << " lost:\n" << read_file(r.log);
    const long long detect = lost.back() - killed_at;
    std::printf("[detection] %s noticed robot %d lost %lld ms after SIGKILL\n", r.name.c_str(), victim->id, detect);
    EXPECT_LT(detect, 3000) << r.name;
  }
  // Restart: it rejoins, and catches up from the transient-local topics
  // (nobody re-sends the mission: the operator's link is gone).
  std::this_thread::sleep_for(2s);
  const long long restarted_at = wall_ms();
  t.start_robot(*victim);
  for (const auto& r : t.plan.robots) {
    if (r.id == victim->id) continue;
    EXPECT_TRUE(wait_for(
        [&] {
          for (long long j : teammate_events(r.log, victim->id, "joined"))
            if (j >= restarted_at) return true;
          return false;
        },
        30s))
        << r.name << " never saw robot " << victim->id << " join again";
  }
  ASSERT_TRUE(wait_for([&] { return !t.procs.running(t.world); }, 240s)) << "the world did not end";
  for (const auto& [id, pid] : t.daemons) t.procs.stop(pid, 8s);
  const json r = json::parse(read_file(o.out_dir + "/report.json"));
  expect_report_ok(r, 3);
  const std::string vid = std::to_string(victim->id);
  std::printf("[rejoin] robot %s after restart: phase %s, mode %s, %d steps, rejoined %d time(s)\n", vid.c_str(),
              r["robot_status"][vid].value("phase", "?").c_str(), r["robot_status"][vid].value("mode", "?").c_str(),
              r["robot_status"][vid].value("steps", 0), r["robot_liveness"][vid].value("rejoined", 0));
  // Caught up: the restarted agent left WaitMission (mission and accepted
  // allocation came from the leader's transient-local samples).
  const std::string phase = r["robot_status"][vid].value("phase", "");
  EXPECT_TRUE(phase == "running" || phase == "done") << phase;
  EXPECT_GE(r["robot_liveness"][vid].value("presumed_dead", 0), 1);
  t.procs.stop_all(5s);
  EXPECT_TRUE(processes_mentioning(o.out_dir).empty());
  remove_unless_failed(o.out_dir);
}

// ---- network namespaces ------------------------------------------------

int sh(const std::string& cmd) { return std::system((cmd + " >/dev/null 2>&1").c_str()); }

class Namespaces {
 public:
  explicit Namespaces(std::vector<std::string> members) : members_(std::move(members)) {}
  ~Namespaces() { remove(); }
  // hub (bridge) + one namespace per member, veth member:eth0 <-> hub:vN.
  bool create(std::string* why) {
    hub_ = fmt::format("dvlch{}", getpid());
    if (sh("ip netns add " + hub_) != 0) return fail(why, "ip netns add failed");
    created_.push_back(hub_);
    sh("ip -n " + hub_ + " link add br0 type bridge");
    sh("ip -n " + hub_ + " link set br0 up");
    for (size_t i = 0; i < members_.size(); ++i) {
      const std::string ns = name(i);
      if (sh("ip netns add " + ns) != 0) return fail(why, "ip netns add " + ns);
      created_.push_back(ns);
      const std::string a = fmt::format("dv{}a{}", getpid() % 100000, i), b = fmt::format("dv{}b{}", getpid() % 100000, i);
      if (sh(fmt::format("ip link add {} type veth peer name {}", a, b)) != 0) return fail(why, "veth");
      sh(fmt::format("ip link set {} netns {}", a, ns));
      sh(fmt::format("ip link set {} netns {}", b, hub_));
      sh(fmt::format("ip -n {} link set {} name eth0", ns, a));
      sh(fmt::format("ip -n {} addr add {}/24 dev eth0", ns, address(i)));
      sh(fmt::format("ip -n {} link set eth0 up", ns));
      sh(fmt::format("ip -n {} link set lo up", ns));
      sh(fmt::format("ip -n {} link set {} master br0", hub_, b));
      sh(fmt::format("ip -n {} link set {} up", hub_, b));
    }
    for (size_t i = 1; i < members_.size(); ++i)
      if (sh(fmt::format("ip netns exec {} ping -c 1 -W 2 {}", name(0), address(i))) != 0)
        return fail(why, "no ping from " + name(0) + " to " + address(i));
    return true;
  }
  void remove() {
    for (auto it = created_.rbegin(); it != created_.rend(); ++it) sh("ip netns del " + *it);
    created_.clear();
  }
  std::string name(size_t i) const { return fmt::format("dvlc{}{}", getpid(), members_[i]); }
  static std::string address(size_t i) { return fmt::format("10.77.{}.{}", getpid() % 200, 10 + i); }
  std::vector<std::string> exec(size_t i) const { return {"/usr/sbin/ip", "netns", "exec", name(i)}; }
  size_t size() const { return members_.size(); }

 private:
  bool fail(std::string* why, const std::string& w) {
    *why = w;
    return false;
  }
  std::vector<std::string> members_;
  std::string hub_;
  std::vector<std::string> created_;
};

TEST(MultiprocessMission, HomeAcrossNetworkNamespaces) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root for ip netns (running as uid " << geteuid() << ")";
  if (!fs::exists("/usr/sbin/ip") && !fs::exists("/sbin/ip")) GTEST_SKIP() << "the ip command is missing (iproute2)";
  LaunchOptions o;
  o.scenario = "home";
  o.out_dir = fresh_dir("netns");
  o.speed = kSpeed;
  o.budget_s = kBudgetS;
  o.team_domain = 44;
  o.sim_domain = 45;
  o.bin_dir = DVLC_BIN_DIR;
  // UDP CAN is a bus on one host's loopback: across hosts the manipulator's
  // base and arm go over the simulator link.
  o.no_can = true;
  // Members: world, then the robots (ids 0..2 from the scenario).
  LaunchPlan probe = make_launch_plan(o);
  std::vector<std::string> members = {"w"};
  for (const auto& r : probe.robots) members.push_back("r" + std::to_string(r.id));
  Namespaces ns(members);
  std::string why;
  if (!ns.create(&why)) {
    ns.remove();
    GTEST_SKIP() << "cannot build the namespaces here: " << why;
  }
  // cyclonedds-hosts.xml style: the veth interface, every member a unicast peer.
  std::string peers;
  for (size_t i = 0; i < ns.size(); ++i) peers += fmt::format("        <Peer address=\"{}\"/>\n", Namespaces::address(i));
  const std::string xml = o.out_dir + "/cyclonedds-netns.xml";
  std::ofstream(xml) << "<CycloneDDS xmlns=\"https://cdds.io/config\">\n  <Domain id=\"any\">\n    <General>\n"
                        "      <Interfaces><NetworkInterface name=\"eth0\"/></Interfaces>\n"
                        "      <AllowMulticast>false</AllowMulticast>\n    </General>\n    <Discovery>\n"
                        "      <ParticipantIndex>auto</ParticipantIndex>\n      <MaxAutoParticipantIndex>16</MaxAutoParticipantIndex>\n"
                        "      <Peers>\n" << peers << "      </Peers>\n      <LeaseDuration>3s</LeaseDuration>\n"
                        "      <SPDPInterval>500ms</SPDPInterval>\n    </Discovery>\n  </Domain>\n</CycloneDDS>\n";
  o.cyclonedds = xml;
  Team t;
  t.plan = make_launch_plan(o);
  t.prefix[-1] = ns.exec(0);
  for (size_t i = 0; i < t.plan.robots.size(); ++i) t.prefix[t.plan.robots[i].id] = ns.exec(i + 1);
  const auto t0 = std::chrono::steady_clock::now();
  t.start_world();
  for (const auto& r : t.plan.robots) t.start_robot(r);
  ASSERT_TRUE(wait_for([&] { return t.world_running(); }, 120s)) << read_file(t.plan.world_log);
  send_mission_now(o, t.plan, ns.exec(0));
  ASSERT_TRUE(wait_for([&] { return !t.procs.running(t.world); }, 240s)) << "the world did not end";
  for (const auto& [id, pid] : t.daemons) t.procs.stop(pid, 8s);
  t.procs.stop_all(5s);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(fs::exists(o.out_dir + "/report.json")) << read_file(t.plan.world_log);
  const json r = json::parse(read_file(o.out_dir + "/report.json"));
  std::printf("[mission] home across %zu namespaces: success %d, completion %s sim s, %.1f s wall\n", ns.size(),
              r.value("success", false), r["completion_time_s"].dump().c_str(), wall);
  expect_report_ok(r, t.plan.robots.size());
  EXPECT_TRUE(processes_mentioning(o.out_dir).empty());
  ns.remove();
  remove_unless_failed(o.out_dir);
}

}  // namespace
}  // namespace dvlc::tools
