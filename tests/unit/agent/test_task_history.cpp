// The found-target records of the task history: a repeated sighting is not a
// second target, and a report fixed from afar (or by the map ray) is moved by
// a LiDAR fix from much nearer, never by a worse one.
#include <gtest/gtest.h>

#include "onboard/agent/task_history.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {
constexpr double kSame = 1.8, kRatio = 0.6, kShift = 0.3;
FoundTarget fix(hal::Vec2 p, double range, bool ray, int by = 1) { return {"person", false, p, by, range, ray}; }
}  // namespace

TEST(TaskHistory, RepeatedSightingIsOneTarget) {
  TaskHistory h(10);
  EXPECT_TRUE(h.add_found({"person", false, {14.55, 1.46}, 1}, kSame, "found person at (14.6, 1.5)"));
  EXPECT_FALSE(h.add_found({"person", false, {14.0, 1.2}, 2}, kSame, "found person at (14.0, 1.2)"));
  EXPECT_TRUE(h.add_found({"person", false, {19.8, 10.3}, 2}, kSame, "found person at (19.8, 10.3)"));
  EXPECT_EQ(h.found().size(), 2u);
}

TEST(TaskHistory, AFarFixIsCorrectedByANearLidarFix) {
  TaskHistory h(10);
  ASSERT_TRUE(h.add_found({"person", false, {14.55, 1.46}, 1}, kSame, "found"));
  // The first fix's data: recorded, nothing moves.
  EXPECT_FALSE(h.refine_found(fix({14.55, 1.46}, 12.85, false), kSame, kRatio, kShift));
  // Not near enough (12.85 x 0.6 = 7.7 m) or a map ray: no correction.
  EXPECT_FALSE(h.refine_found(fix({13.7, 1.1}, 9.0, false), kSame, kRatio, kShift));
  EXPECT_FALSE(h.refine_found(fix({13.7, 1.1}, 3.0, true), kSame, kRatio, kShift));
  // Another robot's fix does not move this robot's record.
  EXPECT_FALSE(h.refine_found(fix({13.7, 1.1}, 3.0, false, 2), kSame, kRatio, kShift));
  // Another target class, or farther than the same-target distance: no.
  FoundTarget cup = fix({13.7, 1.1}, 3.0, false);
  cup.target = "cup";
  EXPECT_FALSE(h.refine_found(cup, kSame, kRatio, kShift));
  EXPECT_FALSE(h.refine_found(fix({16.6, 1.46}, 3.0, false), kSame, kRatio, kShift));
  EXPECT_NEAR(h.found()[0].position.x, 14.55, 1e-9);
  // A LiDAR fix from 3 m: moved there.
  EXPECT_TRUE(h.refine_found(fix({13.7, 1.1}, 3.0, false), kSame, kRatio, kShift));
  EXPECT_NEAR(h.found()[0].position.x, 13.7, 1e-9);
  EXPECT_NEAR(h.found()[0].fix_range, 3.0, 1e-9);
  EXPECT_EQ(h.found().size(), 1u);
  // A shift under min_shift is not a correction.
  EXPECT_FALSE(h.refine_found(fix({13.75, 1.1}, 1.0, false), kSame, kRatio, kShift));
}

TEST(TaskHistory, AMapRayReportIsCorrectedByAnyLidarFix) {
  TaskHistory h(10);
  ASSERT_TRUE(h.add_found({"person", false, {7.95, 12.16}, 1}, kSame, "found"));
  EXPECT_FALSE(h.refine_found(fix({7.95, 12.16}, 2.76, true), kSame, kRatio, kShift));
  EXPECT_TRUE(h.refine_found(fix({7.55, 11.0}, 2.5, false), kSame, kRatio, kShift)) << "a LiDAR fix beats a ray";
  EXPECT_FALSE(h.found()[0].fix_ray);
}
