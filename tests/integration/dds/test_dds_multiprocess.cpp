// Teammates in separate processes (fork + exec of dds_teammate) over real
// Cyclone DDS on loopback: a SIGKILLed teammate is reported lost within 3 s
// and catches up with the transient-local team state when it comes back;
// packet loss injected in Cyclone (XmitLossiness) thins best-effort state
// while reliable statements all arrive, byte for byte as the sender counted.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <set>
#include <sstream>

#include "dds_test_util.hpp"

namespace dvlc::onboard {
namespace {

using namespace std::chrono_literals;
using ddstest::drain;
using ddstest::loopback_config;
using ddstest::open_link;
using ddstest::wait_until;
using Steady = std::chrono::steady_clock;

// A helper process with its stdout on a pipe; killed (SIGKILL) and reaped
// when it goes out of scope.
class Child {
 public:
  explicit Child(std::vector<std::string> args) {
    int fds[2];
    if (pipe(fds) != 0) throw std::runtime_error("pipe");
    pid_ = fork();
    if (pid_ == 0) {
      dup2(fds[1], STDOUT_FILENO);
      close(fds[0]);
      close(fds[1]);
      std::vector<char*> argv;
      static std::string bin = DDS_TEAMMATE_BIN;
      argv.push_back(bin.data());
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(bin.c_str(), argv.data());
      _exit(127);
    }
    close(fds[1]);
    out_ = fds[0];
  }
  ~Child() {
    kill_now();
    if (out_ >= 0) close(out_);
  }
  void kill_now() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
      pid_ = -1;
    }
  }
  // Next line starting with `prefix` (others are kept in `log`), or "".
  std::string wait_line(const std::string& prefix, std::chrono::milliseconds timeout) {
    const auto end = Steady::now() + timeout;
    for (;;) {
      for (size_t nl; (nl = buf_.find('\n')) != std::string::npos;) {
        std::string line = buf_.substr(0, nl);
        buf_.erase(0, nl + 1);
        log += line + "\n";
        if (line.rfind(prefix, 0) == 0) return line;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Steady::now()).count();
      pollfd p{out_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(std::max<long long>(left, 0))) <= 0) {
        if (left <= 0) return "";
        continue;
      }
      char tmp[4096];
      const ssize_t n = read(out_, tmp, sizeof(tmp));
      if (n <= 0) return "";
      buf_.append(tmp, static_cast<size_t>(n));
    }
  }
  std::string log;

 private:
  pid_t pid_ = -1;
  int out_ = -1;
  std::string buf_;
};

std::vector<std::string> teammate_args(int domain, int robot, const std::string& team) {
  return {"--domain", std::to_string(domain), "--robot", std::to_string(robot), "--team", team};
}

TEST(DdsMultiprocess, KilledTeammateIsLostWithin3sAndCatchesUpAfterRestart) {
  constexpr int kDomain = 77;
  ddstest::TestClock clock;
  auto a = open_link(loopback_config(kDomain, 0, {0, 1, 2}), clock);
  auto c = open_link(loopback_config(kDomain, 2, {0, 1, 2}), clock);
  a->publish(MissionMsg{"Find the clock and check the garage.", 0});
  a->publish(AllocationAccepted{"{}", {"west", "garage", "door"}});
  a->publish(AssistRequestMsg{42, "closed door", {8, 6.7}, {8.6, 6.7}, "open_door", 1});

  auto args = teammate_args(kDomain, 1, "0,1,2");
  args.insert(args.end(), {"--claim", "--report"});
  auto helper = std::make_unique<Child>(args);
  ASSERT_NE(helper->wait_line("READY", 15s), "") << helper->log;
  ASSERT_TRUE(wait_until([&] { a->poll(), c->poll(); return a->is_alive(1) && c->is_alive(1); }, 5s));
  // The teammate's claims arrive (what the survivors must release later).
  bool goal = false, accept = false;
  ASSERT_TRUE(wait_until(
      [&] {
        for (auto& e : drain(*a)) {
          goal |= std::holds_alternative<GoalMsg>(e.body) && e.sender == 1;
          accept |= std::holds_alternative<AssistAcceptMsg>(e.body) && e.sender == 1;
        }
        drain(*c);
        return goal && accept;
      },
      5s));
  a->take_teammate_events();
  c->take_teammate_events();

  helper->kill_now();  // SIGKILL: no goodbye on the wire
  const auto killed = Steady::now();
  double lost_a = -1, lost_c = -1;
  wait_until(
      [&] {
        const double t = std::chrono::duration<double>(Steady::now() - killed).count();
        drain(*a);
        drain(*c);
        for (auto& e : a->take_teammate_events()) {
          std::printf("robot 0: teammate %d %s at %.3f s\n", e.robot, to_string(e.kind), t);
          if (e.robot == 1 && e.kind == TeammateEvent::Kind::Lost) lost_a = t;
        }
        for (auto& e : c->take_teammate_events()) {
          std::printf("robot 2: teammate %d %s at %.3f s\n", e.robot, to_string(e.kind), t);
          if (e.robot == 1 && e.kind == TeammateEvent::Kind::Lost) lost_c = t;
        }
        return lost_a >= 0 && lost_c >= 0;
      },
      6s);
  std::printf("teammate 1 SIGKILLed: robot 0 noticed after %.3f s, robot 2 after %.3f s\n", lost_a, lost_c);
  ASSERT_GE(lost_a, 0) << a->status();
  ASSERT_GE(lost_c, 0) << c->status();
  EXPECT_LT(lost_a, 3.0);
  EXPECT_LT(lost_c, 3.0);
  EXPECT_EQ(a->lost_teammates(), std::vector<int>{1});
  EXPECT_EQ(a->live_teammates(), std::vector<int>{2});

  // Restart: it rejoins and gets the mission, the allocation and the open
  // assistance request from the survivors' transient-local history.
  const auto restarted = Steady::now();
  args = teammate_args(kDomain, 1, "0,1,2");
  args.push_back("--report");
  helper = std::make_unique<Child>(args);
  ASSERT_NE(helper->wait_line("READY", 15s), "") << helper->log;
  // "GOT <kind> <sender>" lines, printed by the helper before or after READY.
  std::set<std::string> got;
  auto collect = [&] {
    std::istringstream log(helper->log);
    for (std::string kind, tag; log >> tag;) {
      int sender = -1;
      if (tag == "GOT" && log >> kind >> sender && sender == 0) got.insert(kind);
    }
  };
  collect();
  while (!(got.count("mission") && got.count("accepted") && got.count("assist_request")) &&
         !helper->wait_line("GOT", 5s).empty())
    collect();
  EXPECT_TRUE(got.count("mission") && got.count("accepted") && got.count("assist_request")) << helper->log;
  ASSERT_TRUE(wait_until([&] { a->poll(); return a->is_alive(1); }, 5s));
  std::printf("teammate 1 restarted: caught up and seen alive after %.3f s\n",
              std::chrono::duration<double>(Steady::now() - restarted).count());
  bool joined = false;
  for (auto& e : a->take_teammate_events()) joined |= e.robot == 1 && e.kind == TeammateEvent::Kind::Joined;
  EXPECT_TRUE(joined);
  EXPECT_TRUE(a->lost_teammates().empty());
}

// Restarted before the old incarnation's lease ran out: still seen as Joined.
TEST(DdsMultiprocess, FastRestartIsReportedAsJoinedAgain) {
  constexpr int kDomain = 78;
  ddstest::TestClock clock;
  auto a = open_link(loopback_config(kDomain, 0, {0, 1}), clock);
  auto helper = std::make_unique<Child>(teammate_args(kDomain, 1, "0,1"));
  ASSERT_NE(helper->wait_line("READY", 15s), "") << helper->log;
  ASSERT_TRUE(wait_until([&] { a->poll(); return a->is_alive(1); }, 5s));
  a->take_teammate_events();
  helper->kill_now();
  helper = std::make_unique<Child>(teammate_args(kDomain, 1, "0,1"));
  const auto restarted = Steady::now();
  int joined = 0, lost = 0;
  ASSERT_TRUE(wait_until(
      [&] {
        a->poll();
        for (auto& e : a->take_teammate_events()) {
          joined += e.robot == 1 && e.kind == TeammateEvent::Kind::Joined;
          lost += e.robot == 1 && e.kind == TeammateEvent::Kind::Lost;
        }
        return joined > 0;
      },
      5s));
  std::printf("fast restart: joined again after %.3f s (lost events in between: %d)\n",
              std::chrono::duration<double>(Steady::now() - restarted).count(), lost);
  std::this_thread::sleep_for(1500ms);  // the old incarnation's lease expires meanwhile
  a->poll();
  EXPECT_TRUE(a->is_alive(1)) << a->status();
}

TEST(DdsMultiprocess, XmitLossinessThinsBestEffortStateButReliableStatementsAllArrive) {
  constexpr int kDomain = 76;
  constexpr int kBurst = 400;
  ddstest::TestClock clock;
  auto a = open_link(loopback_config(kDomain, 0, {0, 1}), clock);
  auto args = teammate_args(kDomain, 1, "0,1");
  args.insert(args.end(), {"--extra", "<Internal><Test><XmitLossiness>200</XmitLossiness></Test></Internal>",
                           "--burst", std::to_string(kBurst), "--state-hz", "0.01", "--wait-mission"});
  Child helper(args);
  int states = 0, statements = 0;
  auto pump = [&] {
    for (auto& e : drain(*a)) {
      states += std::holds_alternative<RobotStateMsg>(e.body);
      statements += std::holds_alternative<DiscoveryMsg>(e.body);
    }
  };
  // Drain in a tight loop while the burst runs (the state reader keeps 1).
  std::string ready;
  const auto end = Steady::now() + 30s;
  while (ready.empty() && Steady::now() < end) {
    pump();
    ready = helper.wait_line("READY", 1ms);
  }
  ASSERT_FALSE(ready.empty()) << helper.log;
  // Samples written before this side has discovered the writer would be lost
  // (or only the transient-local depth replayed): start the burst once the
  // helper's writers are matched here too.
  ASSERT_TRUE(wait_until(
      [&] {
        pump();
        for (size_t t = 0; t + 1 < kTeamTopicCount; ++t)
          if (a->matched_writers(static_cast<TeamTopic>(t)) < 1) return false;
        return true;
      },
      20s));
  a->publish(MissionMsg{"go", 0});
  std::string sent;
  while (sent.empty() && Steady::now() < end) {
    pump();
    std::this_thread::sleep_for(100us);
    sent = helper.wait_line("SENT", 0ms);
  }
  ASSERT_FALSE(sent.empty()) << helper.log;
  ASSERT_TRUE(wait_until([&] { pump(); return statements >= kBurst; }, 10s))
      << statements << " statements\n" << a->status() << helper.log;
  unsigned long long st_n = 0, st_b = 0, be_n = 0, be_b = 0;
  ASSERT_EQ(std::sscanf(sent.c_str(), "SENT statements=%llu/%llu state=%llu/%llu", &st_n, &st_b, &be_n, &be_b), 4);
  const auto& rx = a->dds_stats().by_topic;
  std::printf("20%% packet loss: state %d of %llu arrived (best-effort), statements %d of %llu (reliable); "
              "statements bytes sent %llu received %llu\n",
              states, be_n, statements, st_n, st_b,
              (unsigned long long)rx[static_cast<size_t>(TeamTopic::Statements)].bytes_received);
  EXPECT_EQ(statements, kBurst);
  EXPECT_EQ(rx[static_cast<size_t>(TeamTopic::Statements)].bytes_received, st_b);
  EXPECT_LT(states, static_cast<int>(be_n) * 95 / 100);
  EXPECT_GT(states, static_cast<int>(be_n) * 50 / 100);
}

}  // namespace
}  // namespace dvlc::onboard
