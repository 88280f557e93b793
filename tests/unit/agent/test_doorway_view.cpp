// The LiDAR's verdict on a doorway (onboard/agent/doorway_view.hpp), on sweeps
// cast in the test against a wall with a 1.1 m doorway at y = 7 (x 3..4.1)
// and a far wall behind it at y = 3.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "onboard/agent/doorway_view.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

struct Seg {
  hal::Vec2 a, b;
};

std::optional<double> hit(hal::Vec2 o, hal::Vec2 d, const Seg& s) {
  const double ex = s.b.x - s.a.x, ey = s.b.y - s.a.y;
  const double den = d.x * ey - d.y * ex;
  if (std::fabs(den) < 1e-12) return std::nullopt;
  const double t = ((s.a.x - o.x) * ey - (s.a.y - o.y) * ex) / den;
  const double w = ((s.a.x - o.x) * d.y - (s.a.y - o.y) * d.x) / den;
  if (t <= 1e-6 || w < 0 || w > 1) return std::nullopt;
  return t;
}

// A 16-ring sweep (-15..15 deg, 0.4 deg azimuth) from `sensor` (z = height),
// in the sensor's frame, against the segments (2.1 m tall) and the floor.
hal::LidarScan sweep(const hal::Pose& sensor, const std::vector<Seg>& segs) {
  hal::LidarScan scan;
  const double c = std::cos(sensor.yaw), s = std::sin(sensor.yaw);
  for (int ring = 0; ring < 16; ++ring) {
    const double el = (-15.0 + 2.0 * ring) * M_PI / 180;
    for (double az = -M_PI; az < M_PI; az += 0.4 * M_PI / 180) {
      const hal::Vec2 d{std::cos(az + sensor.yaw), std::sin(az + sensor.yaw)};
      double best = 30;  // horizontal distance
      for (const auto& g : segs)
        if (auto t = hit({sensor.x, sensor.y}, d, g)) {
          const double z = sensor.z + *t * std::tan(el);
          if (z >= 0 && z <= 2.1) best = std::min(best, *t);
        }
      if (el < 0) best = std::min(best, sensor.z / std::tan(-el));
      if (best >= 30) continue;
      const double wx = best * d.x, wy = best * d.y, wz = best * std::tan(el);
      scan.points.push_back({static_cast<float>(c * wx + s * wy), static_cast<float>(-s * wx + c * wy),
                             static_cast<float>(wz)});
      scan.ring.push_back(static_cast<uint8_t>(ring));
    }
  }
  return scan;
}

std::vector<Seg> building(bool door_closed, bool leaf_on_our_side = false) {
  std::vector<Seg> v{{{-5, 7}, {3, 7}}, {{4.1, 7}, {12, 7}}, {{-5, 3}, {12, 3}}, {{-5, 3}, {-5, 12}},
                     {{12, 3}, {12, 12}}, {{-5, 12}, {12, 12}}};
  if (door_closed) v.push_back({{3, 7}, {4.1, 7}});
  // Swung open towards the sensor's side about the hinge at (3, 7), almost
  // flat against the wall.
  if (leaf_on_our_side) {
    const double a = 0.96 * M_PI;
    v.push_back({{3, 7}, {3 + 1.1 * std::cos(a), 7 + 1.1 * std::sin(a)}});
  }
  return v;
}

const hal::Vec2 kNormal{0, 1};  // towards the corridor the sensor stands in

}  // namespace

TEST(DoorwayView, ClosedDoorSeenFromInFrontIsClosed) {
  const hal::Pose sensor{3.55, 7.6, 0.45, -M_PI / 2};
  const auto v = view_doorway(sweep(sensor, building(true)), sensor, {3.55, 7.0}, kNormal);
  EXPECT_EQ(v.state, DoorwayState::Closed) << "gap " << v.gap_m;
  EXPECT_LT(v.gap_m, 0.2);
  EXPECT_GE(v.blocked_bins, 20);
}

TEST(DoorwayView, OpenDoorwayIsOpenAndAsWideAsTheDoor) {
  const hal::Pose sensor{3.55, 7.6, 0.45, -M_PI / 2};
  const auto v = view_doorway(sweep(sensor, building(false, true)), sensor, {3.55, 7.0}, kNormal);
  EXPECT_EQ(v.state, DoorwayState::Open);
  EXPECT_NEAR(v.gap_m, 1.1, 0.25);
  // Its ends lie on the door's line, within the jambs (x 3..4.1), as far
  // apart as the gap is wide.
  for (const hal::Vec2 e : {v.gap_a, v.gap_b}) {
    EXPECT_NEAR(e.y, 7.0, 1e-9);
    EXPECT_GE(e.x, 3.0 - 0.1);
    EXPECT_LE(e.x, 4.1 + 0.1);
  }
  EXPECT_NEAR(std::hypot(v.gap_b.x - v.gap_a.x, v.gap_b.y - v.gap_a.y), v.gap_m, 1e-9);
  EXPECT_NEAR((v.gap_a.x + v.gap_b.x) / 2, 3.55, 0.15) << "the gap is centred on the doorway";
}

TEST(DoorwayView, GapEndsDoNotDependOnWhereTheFixWas) {
  const hal::Pose sensor{3.55, 7.6, 0.45, -M_PI / 2};
  const auto scan = sweep(sensor, building(false));
  const auto a = view_doorway(scan, sensor, {3.0, 7.0}, kNormal);
  const auto b = view_doorway(scan, sensor, {4.1, 7.0}, kNormal);
  ASSERT_EQ(a.state, DoorwayState::Open);
  ASSERT_EQ(b.state, DoorwayState::Open);
  EXPECT_NEAR(std::min(a.gap_a.x, a.gap_b.x), std::min(b.gap_a.x, b.gap_b.x), 0.1 + 1e-9);
  EXPECT_NEAR(std::max(a.gap_a.x, a.gap_b.x), std::max(b.gap_a.x, b.gap_b.x), 0.1 + 1e-9);
}

TEST(DoorwayView, FixAtEitherEndOfTheDoorGivesTheSameVerdict) {
  const hal::Pose sensor{3.55, 7.6, 0.45, -M_PI / 2};
  for (const hal::Vec2 fix : {hal::Vec2{3.0, 7.0}, hal::Vec2{4.1, 7.05}, hal::Vec2{2.7, 6.95}}) {
    EXPECT_EQ(view_doorway(sweep(sensor, building(true)), sensor, fix, kNormal).state, DoorwayState::Closed)
        << fix.x;
    EXPECT_EQ(view_doorway(sweep(sensor, building(false)), sensor, fix, kNormal).state, DoorwayState::Open) << fix.x;
  }
}

TEST(DoorwayView, StandingAtTheHingeFacingTheWallStillSeesTheClosedLeaf) {
  // The base stood at the hinge end, its front to the wall: the camera may
  // miss the door; the sweep's rays still stop on the closed leaf.
  const hal::Pose sensor{2.6, 7.55, 0.45, -M_PI / 2 - 0.3};
  const auto closed = view_doorway(sweep(sensor, building(true)), sensor, {3.0, 7.0}, kNormal);
  EXPECT_EQ(closed.state, DoorwayState::Closed) << "gap " << closed.gap_m;
  const auto open = view_doorway(sweep(sensor, building(false, true)), sensor, {3.0, 7.0}, kNormal);
  EXPECT_EQ(open.state, DoorwayState::Open) << "gap " << open.gap_m;
}

TEST(DoorwayView, TheSweepIsTakenInTheSensorsFrame) {
  // The same place, the body turned: the verdict must not change.
  for (double yaw : {0.0, 1.0, 2.5, -2.0}) {
    const hal::Pose sensor{3.55, 7.6, 0.45, yaw};
    EXPECT_EQ(view_doorway(sweep(sensor, building(true)), sensor, {3.55, 7}, kNormal).state, DoorwayState::Closed)
        << yaw;
    EXPECT_EQ(view_doorway(sweep(sensor, building(false)), sensor, {3.55, 7}, kNormal).state, DoorwayState::Open)
        << yaw;
  }
}

TEST(DoorwayView, NoRaysNearTheLineIsUnknown) {
  const hal::Pose sensor{3.55, 7.6, 0.45, 0};
  EXPECT_EQ(view_doorway(hal::LidarScan{}, sensor, {3.55, 7}, kNormal).state, DoorwayState::Unknown);
  // Only floor returns: nothing reaches the line.
  const auto floor_only = view_doorway(sweep(sensor, {}), sensor, {3.55, 7}, kNormal);
  EXPECT_EQ(floor_only.state, DoorwayState::Unknown);
  // A line far from the door (another wall, no door in it) is closed, not open.
  EXPECT_EQ(view_doorway(sweep(sensor, building(false)), sensor, {9.0, 7.0}, kNormal).state, DoorwayState::Closed);
}

TEST(DoorwayView, NarrowGapIsNotAnOpenDoor) {
  // A 0.4 m slot in the wall is not a doorway a robot fits through.
  std::vector<Seg> v{{{-5, 7}, {3.35, 7}}, {{3.75, 7}, {12, 7}}, {{-5, 3}, {12, 3}}};
  const hal::Pose sensor{3.55, 7.6, 0.45, -M_PI / 2};
  const auto r = view_doorway(sweep(sensor, v), sensor, {3.55, 7}, kNormal);
  EXPECT_EQ(r.state, DoorwayState::Closed) << "gap " << r.gap_m;
  EXPECT_NEAR(r.gap_m, 0.4, 0.15);
}
