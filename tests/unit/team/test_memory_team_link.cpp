#include <gtest/gtest.h>

#include "hal/manual_clock.hpp"
#include "onboard/team/memory_team_link.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
using namespace std::chrono_literals;

TEST(MemoryTeamLink, DeliversToOthersAfterLatency) {
  hal::ManualClock clock;
  MemoryTeamBus bus(clock, 200ms, 0.0, 1);
  MemoryTeamLink a(bus, 0), b(bus, 1), c(bus, 2);
  a.publish(GoalMsg{true, {1, 2}});
  EXPECT_FALSE(b.receive().has_value());
  clock.advance(199ms);
  EXPECT_FALSE(b.receive().has_value());
  clock.advance(1ms);
  auto e = b.receive();
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->sender, 0);
  EXPECT_EQ(e->seq, 1u);
  EXPECT_TRUE(c.receive().has_value());
  EXPECT_FALSE(a.receive().has_value()) << "a sender does not hear itself";
  EXPECT_GT(a.stats().bytes_sent, 0u);
  EXPECT_EQ(b.stats().bytes_received, a.stats().bytes_sent);
}

// Packet loss on a reliable topic is delay, in order; on the best-effort
// state topic it is loss.
TEST(MemoryTeamLink, PacketLossDelaysReliableMessagesInOrderAndLosesState) {
  hal::ManualClock clock;
  MemoryTeamBus bus(clock, 0ms, 0.3, 42);
  MemoryTeamLink a(bus, 0), b(bus, 1);
  for (int i = 0; i < 1000; ++i) {
    a.publish(GoalMsg{true, {double(i), 2}});
    a.publish(RobotStateMsg{});
    clock.advance(10ms);
  }
  int goals = 0, states = 0;
  double last_x = -1;
  for (int step = 0; step < 1000; ++step) {  // 10 s more: every retransmission through
    while (auto e = b.receive()) {
      if (const auto* g = std::get_if<GoalMsg>(&e->body)) {
        EXPECT_GT(g->goal.x, last_x) << "goals out of order";
        last_x = g->goal.x;
        ++goals;
      }
      states += std::holds_alternative<RobotStateMsg>(e->body);
    }
    clock.advance(10ms);
  }
  EXPECT_EQ(goals, 1000);
  EXPECT_NEAR(states / 1000.0, 0.7, 0.05);
  EXPECT_EQ(bus.dropped(), 1000u - states);
  EXPECT_EQ(bus.loss_stats().best_effort_lost, 1000u - states);
  EXPECT_GT(bus.loss_stats().retransmissions, 250u);
  EXPECT_GT(bus.loss_stats().max_extra_delay_s, 0.1 - 1e-9);
}

TEST(MemoryTeamLink, MessageDropLosesEveryTopic) {
  hal::ManualClock clock;
  MemoryTeamBus bus(clock, 0ms, 0.0, 42);
  bus.set_drop(0.3);
  MemoryTeamLink a(bus, 0), b(bus, 1);
  for (int i = 0; i < 2000; ++i) a.publish(GoalMsg{true, {1, 2}});
  int got = 0;
  while (b.receive()) ++got;
  EXPECT_NEAR(got / 2000.0, 0.7, 0.04);
  EXPECT_EQ(bus.dropped(), 2000u - got);
  EXPECT_EQ(bus.loss_stats().drops, 2000u - got);
  EXPECT_EQ(bus.loss_stats().retransmissions, 0u);
}

TEST(MemoryTeamLink, DownRobotNeitherSendsNorReceives) {
  hal::ManualClock clock;
  MemoryTeamBus bus(clock, 0ms, 0.0, 1);
  MemoryTeamLink a(bus, 0), b(bus, 1);
  bus.set_down(1, true);
  a.publish(GoalMsg{});
  b.publish(GoalMsg{});
  EXPECT_FALSE(b.receive().has_value());
  EXPECT_FALSE(a.receive().has_value());
  bus.set_down(1, false);
  a.publish(GoalMsg{});
  EXPECT_TRUE(b.receive().has_value());
}
