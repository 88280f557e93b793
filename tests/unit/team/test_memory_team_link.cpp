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

TEST(MemoryTeamLink, LossIsAboutTheConfiguredRate) {
  hal::ManualClock clock;
  MemoryTeamBus bus(clock, 0ms, 0.3, 42);
  MemoryTeamLink a(bus, 0), b(bus, 1);
  for (int i = 0; i < 2000; ++i) a.publish(GoalMsg{true, {1, 2}});
  int got = 0;
  while (b.receive()) ++got;
  EXPECT_NEAR(got / 2000.0, 0.7, 0.04);
  EXPECT_EQ(bus.dropped(), 2000u - got);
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
