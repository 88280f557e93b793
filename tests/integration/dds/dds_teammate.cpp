// A teammate in a process of its own for the multi-process DDS tests.
//   dds_teammate --domain D --robot R --team 0,1,2 [--extra XML] [--state-hz H]
//                [--burst K] [--burst-gap-ms G] [--wait-mission] [--claim] [--report] [--linger-s S]
// Prints (line-buffered): READY once every teammate is discovered; SENT ...
// after a burst; GOT <kind> <sender> the first time a kind arrives (--report);
// STATUS ... on SIGTERM. Exits by itself after --linger-s (default 30 s).
#include <sys/prctl.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <set>
#include <sstream>

#include "dds_test_util.hpp"

using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {
std::atomic<bool> g_stop{false};
void on_term(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the test
  std::signal(SIGTERM, on_term);
  setvbuf(stdout, nullptr, _IOLBF, 0);
  int domain = 0, robot = 1, burst = 0;
  double state_hz = 10, linger_s = 30, burst_gap_ms = 5;
  bool claim = false, report = false, wait_mission = false;
  std::vector<int> team;
  std::string extra;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--domain") domain = std::atoi(next().c_str());
    else if (a == "--robot") robot = std::atoi(next().c_str());
    else if (a == "--team") {
      std::stringstream ss(next());
      for (std::string t; std::getline(ss, t, ',');) team.push_back(std::atoi(t.c_str()));
    } else if (a == "--extra") extra = next();
    else if (a == "--state-hz") state_hz = std::atof(next().c_str());
    else if (a == "--burst") burst = std::atoi(next().c_str());
    else if (a == "--burst-gap-ms") burst_gap_ms = std::atof(next().c_str());
    else if (a == "--claim") claim = true;
    else if (a == "--report") report = true;
    else if (a == "--wait-mission") wait_mission = true;
    else if (a == "--linger-s") linger_s = std::atof(next().c_str());
    else {
      std::fprintf(stderr, "unknown argument %s\n", a.c_str());
      return 2;
    }
  }
  ddstest::TestClock clock;
  std::string err;
  auto link = DdsTeamLink::open(ddstest::loopback_config(domain, robot, team, extra), clock, &err);
  if (!link) {
    std::printf("ERROR %s\n", err.c_str());
    return 1;
  }
  std::set<std::string> seen;
  bool have_mission = false;
  auto pump = [&] {
    while (auto e = link->receive()) {
      have_mission |= std::holds_alternative<MissionMsg>(e->body);
      const std::string k = message_kind(e->body);
      if (report && seen.insert(k).second) std::printf("GOT %s %d\n", k.c_str(), e->sender);
    }
  };
  const int others = static_cast<int>(team.size()) - 1;
  bool ready = ddstest::wait_until(
      [&] {
        pump();
        if (static_cast<int>(link->live_teammates().size()) < others) return false;
        for (size_t t = 0; t + 1 < kTeamTopicCount; ++t)
          if (link->matched_readers(static_cast<TeamTopic>(t)) < others) return false;
        return true;
      },
      10s);
  std::printf(ready ? "READY\n" : "TIMEOUT %s\n", link->status().c_str());
  if (!ready) return 3;
  // The parent publishes the mission once it has matched this process's
  // writers too: discovery done both ways before a burst.
  if (wait_mission && !ddstest::wait_until([&] { pump(); return have_mission; }, 20s)) {
    std::printf("TIMEOUT waiting for the mission\n");
    return 3;
  }
  if (claim) {
    link->publish(GoalMsg{true, {5.0, 5.0}});
    link->publish(AssistAcceptMsg{42, 0});
  }
  RobotStateMsg st;
  st.mode = "explore";
  if (burst > 0) {
    for (int i = 0; i < burst; ++i) {
      st.steps = i;
      link->publish(st);
      link->publish(DiscoveryMsg{"statement " + std::to_string(i), "", false, {1.0 * i, 2.0}});
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(burst_gap_ms));
      pump();
    }
    const auto& by = link->dds_stats().by_topic;
    const auto& s = by[static_cast<size_t>(TeamTopic::Statements)];
    const auto& b = by[static_cast<size_t>(TeamTopic::State)];
    std::printf("SENT statements=%llu/%llu state=%llu/%llu\n", (unsigned long long)s.samples_sent,
                (unsigned long long)s.bytes_sent, (unsigned long long)b.samples_sent, (unsigned long long)b.bytes_sent);
  }
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::duration<double>(1.0 / state_hz));
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(linger_s);
  auto next_state = std::chrono::steady_clock::now();
  while (!g_stop && std::chrono::steady_clock::now() < end) {
    if (std::chrono::steady_clock::now() >= next_state) {
      ++st.steps;
      link->publish(st);
      next_state += period;
    }
    pump();
    std::this_thread::sleep_for(5ms);
  }
  std::printf("STATUS %s", link->status().c_str());
  return 0;
}
