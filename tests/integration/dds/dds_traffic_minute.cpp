// A synthetic minute of team traffic for three robots over real DdsTeamLinks
// (loopback, domain 79), published as the paper's agent does it (event-driven:
// state at 2 Hz; after each exploration step, every ~6 s: map delta, scene,
// candidates, goal; the allocation dialogue at the start; one assistance
// exchange; a few discoveries; termination), on a virtual clock and as fast
// as the link takes it. Prints bytes per topic and per robot, and the average
// rate over the minute. Exit code 1 when a message was lost or the average
// exceeds the 20 kB/s per robot target.
#include <cstdio>
#include <random>

#include "dds_test_util.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc::onboard;
using namespace std::chrono_literals;

namespace {

// Cells revealed by one exploration step: `rows` rows of a free run closed by
// a wall, separated by unchanged gaps (value 0), as RLE pairs (varint, value).
MapDeltaMsg synthetic_delta(std::mt19937& rng, int rows) {
  MapDeltaMsg m;
  auto put = [&](uint32_t run, uint8_t value) {
    for (; run >= 0x80; run >>= 7) m.rle.push_back(static_cast<uint8_t>(run | 0x80));
    m.rle.push_back(static_cast<uint8_t>(run));
    m.rle.push_back(value);
  };
  m.first_index = rng() % 40000;
  for (int r = 0; r < rows; ++r) {
    const uint32_t free_run = 30 + rng() % 40, wall = rng() % 3;
    put(240 - free_run - wall, 0);
    put(free_run, 1);
    if (wall) put(wall, 2);
    m.cell_count += free_run + wall;
  }
  return m;
}

}  // namespace

int main() {
  constexpr int kDomain = 79;
  constexpr double kMinute = 60.0;
  const std::vector<int> team = {0, 1, 2};
  dvlc::hal::ManualClock clock;
  std::vector<std::unique_ptr<DdsTeamLink>> links;
  for (int id : team) links.push_back(ddstest::open_link(ddstest::loopback_config(kDomain, id, team), clock));
  std::vector<DdsTeamLink*> raw;
  for (auto& l : links) raw.push_back(l.get());
  if (!ddstest::wait_until([&] { return ddstest::all_discovered(raw); }, 10s)) {
    std::printf("discovery timed out\n%s", links[0]->status().c_str());
    return 1;
  }
  std::mt19937 rng(1);
  uint64_t expected = 0, received = 0;
  auto pub = [&](int r, const TeamMessage& m) {
    links[r]->publish(m);
    if (topic_of(m) != TeamTopic::State) expected += 2;
  };
  auto pump = [&] {
    for (auto& l : links)
      for (auto& e : ddstest::drain(*l)) received += topic_of(e.body) != TeamTopic::State;
  };
  // The allocation dialogue (leader 0), once.
  pub(0, MissionMsg{"Find the clock and check the garage.", 0});
  pub(0, AllocationProposal{1, R"({"0":"search the living room and kitchen","1":"search the garage side","2":"stand by to open doors and pick up"})"});
  pub(1, AllocationReview{1, true, "ok"});
  pub(2, AllocationReview{1, true, "ok, I can open the garage door"});
  pub(0, AllocationAccepted{R"({"0":"living room, kitchen","1":"garage side","2":"doors"})",
                            {"search the living room and kitchen", "search the garage side", "open doors"}});
  const int steps = static_cast<int>(kMinute * 2);  // 0.5 s ticks
  for (int tick = 0; tick < steps; ++tick) {
    clock.advance(500ms);
    for (int r = 0; r < 3; ++r) {
      RobotStateMsg st;
      st.pose = {10.0 + tick * 0.1, 5.0 + r, r == 2 ? 0.0 : 1.5, 0.3 * tick};
      st.mode = "explore";
      st.has_goal = true;
      st.goal = {12.0, 7.0};
      st.steps = tick / 12;
      links[r]->publish(st);
      if ((tick + 4 * r) % 12 == 0) {  // an exploration step every 6 s
        pub(r, synthetic_delta(rng, 60));
        pub(r, SceneMsg{{10.0 + r, 5.0}, "a hallway with a door to the garage", {"door,8.0,6.7", "plant,9.5,4.0"}});
        CandidatesMsg c;
        for (int k = 0; k < 8; ++k) c.candidates.push_back({{1.0 * k, 2.0 * r}, k % 3 == 0, k % 3 ? "" : "door"});
        pub(r, c);
        pub(r, GoalMsg{true, {1.0 * tick, 2.0 * r}});
      }
    }
    if (tick == 40) pub(1, DiscoveryMsg{"found the garage", "Garage", true, {3.0, 4.0}});
    if (tick == 50) pub(1, AssistRequestMsg{1, "closed door", {8.0, 6.7}, {8.6, 6.7}, "open_door", 2});
    if (tick == 51) pub(2, AssistAcceptMsg{1, 1});
    if (tick == 70) pub(2, AssistDoneMsg{1, 1, true});
    if (tick == 90) pub(0, DiscoveryMsg{"found the clock on the kitchen wall", "clock", false, {3.2, 4.1}});
    pump();
  }
  pub(0, TerminationMsg{"all targets found"});
  ddstest::wait_until(
      [&] {
        pump();
        return received >= expected;
      },
      5s);
  std::printf("synthetic minute, 3 robots: bytes sent per topic (serialized samples)\n");
  std::printf("%-16s %10s %10s %10s %10s %9s\n", "topic", "robot 0", "robot 1", "robot 2", "total", "B/s");
  for (size_t t = 0; t < kTeamTopicCount; ++t) {
    uint64_t total = 0;
    std::printf("%-16s", topic_name(static_cast<TeamTopic>(t)));
    for (auto& l : links) {
      const uint64_t b = l->dds_stats().by_topic[t].bytes_sent;
      total += b;
      std::printf(" %10llu", static_cast<unsigned long long>(b));
    }
    std::printf(" %10llu %9.1f\n", static_cast<unsigned long long>(total), total / kMinute);
  }
  double worst = 0;
  for (auto& l : links) {
    const double rate = l->stats().bytes_sent / kMinute;
    worst = std::max(worst, rate);
    std::printf("robot %d: sent %llu B (%.1f B/s), received %llu B\n", l->self_id(),
                static_cast<unsigned long long>(l->stats().bytes_sent), rate,
                static_cast<unsigned long long>(l->stats().bytes_received));
  }
  std::printf("reliable messages delivered %llu of %llu\n", static_cast<unsigned long long>(received),
              static_cast<unsigned long long>(expected));
  return received >= expected && worst < 20000 ? 0 : 1;
}
