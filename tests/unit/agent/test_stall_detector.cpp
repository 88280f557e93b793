// A body commanded to move that does not: reported once, with the contact
// on the side it pushed towards; slow commands, progress, and pushing back
// and forth are no stall.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/agent/stall_detector.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

TEST(StallDetector, PushingAgainstSomethingIsReportedOnceOnThatSide) {
  StallDetector d(0.35);
  std::optional<hal::Vec2> hit;
  int reports = 0;
  for (int i = 0; i <= 10; ++i)  // 1 s at 10 Hz, commanded 0.5 m/s along +y, not moving
    if (auto c = d.feed(0.1 * i, {2.0, 3.0}, {0.0, 0.5})) {
      hit = c;
      ++reports;
    }
  ASSERT_TRUE(hit);
  EXPECT_EQ(reports, 1);  // within the cooldown: once
  EXPECT_NEAR(hit->x, 2.0, 1e-9);
  EXPECT_NEAR(hit->y, 3.0 + 0.35 + 0.05, 1e-9);
  // Still pushing after the cooldown: reported again.
  bool again = false;
  for (int i = 11; i <= 30; ++i) again = again || d.feed(0.1 * i, {2.0, 3.0}, {0.0, 0.5}).has_value();
  EXPECT_TRUE(again);
}

TEST(StallDetector, MovingOrSlowOrUndecidedIsNoStall) {
  StallDetector moving(0.3), slow(0.3), shaking(0.3);
  for (int i = 0; i <= 20; ++i) {
    const double t = 0.1 * i;
    EXPECT_FALSE(moving.feed(t, {0.5 * t, 0.0}, {0.5, 0.0})) << t;       // 5 cm per step
    EXPECT_FALSE(slow.feed(t, {0.0, 0.0}, {0.05, 0.0})) << t;            // below min_speed
    EXPECT_FALSE(shaking.feed(t, {0.0, 0.0}, {i % 2 ? 0.4 : -0.4, 0.0})) << t;  // no side to blame
  }
  // A pause in the command restarts the window.
  StallDetector paused(0.3);
  for (int i = 0; i <= 20; ++i)
    EXPECT_FALSE(paused.feed(0.1 * i, {0.0, 0.0}, i % 4 == 0 ? hal::Vec2{0, 0} : hal::Vec2{0.4, 0})) << i;
}
