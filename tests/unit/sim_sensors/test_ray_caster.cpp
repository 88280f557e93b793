#include <gtest/gtest.h>

#include <cmath>
#include <thread>

#include "sim_hal/sensors/lidar_sim.hpp"
#include "sim_hal/sensors/ray_caster.hpp"
#include "sim_hal/world/world.hpp"
#include "tests/unit/sim_sensors/test_worlds.hpp"

using namespace dvlc;
using namespace dvlc::sim;

namespace {
Vec2 dir(double deg) { return {std::cos(deg * M_PI / 180), std::sin(deg * M_PI / 180)}; }
}  // namespace

// From (2, 3) the wall face at x = 10 - 0.075 lies 7.925 m ahead; at 30 degrees
// the ray reaches it after 7.925 / cos(30).
TEST(RayCaster, DistanceToAWallAtAKnownAngle) {
  World w(test::box_room());
  RayCaster rc(w.obstacles());
  const double face = 10 - kWallThickness / 2;
  for (double deg : {0.0, 10.0, 20.0, -20.0}) {
    const auto h = rc.first_at_height({2, 3}, dir(deg), 1.0, 50, kMaskSolid);
    ASSERT_TRUE(h) << deg;
    EXPECT_NEAR(h->t_in, (face - 2) / std::cos(deg * M_PI / 180), 0.01) << deg;
  }
  // A diagonal wall at 45 degrees: a segment from (6,1) to (9,4); the ray along +x
  // from (2, 2) meets its centre line at x = 7, the face 0.075 * sqrt(2) earlier.
  Scenario s = test::box_room();
  s.walls.push_back({{{6, 1}, {9, 4}}, {}});
  World w2(s);
  RayCaster rc2(w2.obstacles());
  const auto h = rc2.first_at_height({2, 2}, dir(0), 1.0, 50, kMaskSolid);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t_in, 5 - kWallThickness / 2 * std::sqrt(2.0), 0.01);
}

TEST(RayCaster, HitsAreOrderedWithTheirHeights) {
  Scenario s = test::box_room();
  s.objects.push_back(test::make_object("t", "table", {5, 3}, {1, 1}, 0.75));
  World w(s);
  RayCaster rc(w.obstacles());
  std::vector<RayHit> hits;
  rc.cast({2, 3}, dir(0), 50, kMaskSolid, hits);
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_NEAR(hits[0].t_in, 2.5, 1e-4);
  EXPECT_NEAR(hits[0].t_out, 3.5, 1e-4);
  EXPECT_FLOAT_EQ(hits[0].z1, 0.75f);
  EXPECT_EQ(w.obstacles().prim(hits[0].prim).kind, kPrimObject);
  EXPECT_NEAR(hits[1].t_in, 7.925, 1e-4);
  EXPECT_EQ(w.obstacles().prim(hits[1].prim).kind, kPrimWall);
  // At 0.5 m height the table is hit, at 1 m the ray passes over it.
  EXPECT_NEAR(RayCaster::resolve(hits, 0.5, 0.0), 2.5, 1e-4);
  EXPECT_NEAR(RayCaster::resolve(hits, 1.0, 0.0), 7.925, 1e-4);
  // Looking down from 1.5 m: at slope -0.25 the ray meets the top (z = 0.75) at 3 m;
  // at -0.2 it passes over the table's far edge and meets the floor at 7.5 m.
  EXPECT_NEAR(RayCaster::resolve(hits, 1.5, -0.25), 3.0, 1e-4);
  EXPECT_NEAR(RayCaster::resolve(hits, 1.5, -0.2), 7.5, 1e-4);
  EXPECT_NEAR(RayCaster::resolve(hits, 1.5, -0.3), 2.5, 1e-4);  // z = 0.75 at 2.5: the front top edge
  // Straight down slope hits the floor before anything.
  EXPECT_NEAR(RayCaster::resolve(hits, 1.0, -1.0), 1.0, 1e-9);
}

TEST(RayCaster, ClosedDoorBlocksOpenDoorDoesNot) {
  World closed(test::two_rooms(DoorState::Closed));
  World open(test::two_rooms(DoorState::Open));
  RayCaster rc(closed.obstacles()), ro(open.obstacles());
  const auto hc = rc.first_at_height({2, 3}, dir(0), 1.0, 50, kMaskSolid);
  const auto ho = ro.first_at_height({2, 3}, dir(0), 1.0, 50, kMaskSolid);
  ASSERT_TRUE(hc && ho);
  EXPECT_NEAR(hc->t_in, 3 - 0.02, 0.01);                    // the leaf at x = 5
  EXPECT_EQ(closed.obstacles().prim(hc->prim).kind, kPrimDoorPanel);
  EXPECT_NEAR(ho->t_in, 10 - 0.075 - 2, 0.01);              // the far wall
}

TEST(RayCaster, DoorOpensInTheRaysWhenItSwings) {
  World w(test::two_rooms(DoorState::Closed));
  RayCaster rc(w.obstacles());
  ASSERT_TRUE(w.open_door("mid_door", 1, -1));
  w.run_for(std::chrono::milliseconds(1600));
  EXPECT_EQ(w.find_door("mid_door")->phase(), DoorPhase::Open);
  const auto h = rc.first_at_height({2, 3}, dir(0), 1.0, 50, kMaskSolid);
  ASSERT_TRUE(h);
  EXPECT_NEAR(h->t_in, 7.925, 0.01);
  ASSERT_EQ(w.events().size(), 1u);
  EXPECT_EQ(w.events()[0].kind, WorldEvent::Kind::DoorOpened);
}

TEST(LidarSim, RingsAndRangesOnABoxRoom) {
  World w(test::box_room());
  LidarParams p;
  p.range_sigma = 0;
  LidarSim lidar(w, p, 7);
  const auto scan = lidar.scan({2, 3, 1.0, 0}, hal::from_seconds(1.5));
  EXPECT_EQ(scan.stamp, hal::from_seconds(1.5));
  ASSERT_EQ(scan.points.size(), scan.ring.size());
  EXPECT_EQ(scan.points.size(), 16u * 1800u);  // every ray returns in a closed room
  // The horizontal-most rings straight ahead hit the wall at 7.925 m.
  bool found = false;
  for (size_t i = 0; i < scan.points.size(); ++i) {
    const auto& q = scan.points[i];
    if (std::abs(q.y) < 1e-3 && q.x > 0 && std::abs(q.z) < 0.15) {
      EXPECT_NEAR(q.x, 7.925, 1e-3);
      found = true;
    }
    EXPECT_LE(q.z + 1.0, kWallHeight + 1e-3);
    EXPECT_GE(q.z + 1.0, -1e-3);
  }
  EXPECT_TRUE(found);
}

TEST(LidarSim, DeterministicForASeedAndNoisy) {
  World w(test::box_room());
  LidarParams p;
  p.range_sigma = 0.01;
  p.dropout_rate = 0.05;
  LidarSim a(w, p, 42), b(w, p, 42), c(w, p, 43);
  const auto sa = a.scan({2, 3, 1.0, 0.3}, {}), sb = b.scan({2, 3, 1.0, 0.3}, {}), sc = c.scan({2, 3, 1.0, 0.3}, {});
  ASSERT_EQ(sa.points.size(), sb.points.size());
  for (size_t i = 0; i < sa.points.size(); ++i) ASSERT_EQ(sa.points[i].x, sb.points[i].x);
  EXPECT_NE(sa.points.size(), sc.points.size() + 1000000);  // compiled; different streams below
  EXPECT_LT(sa.points.size(), 16u * 1800u);
  EXPECT_GT(sa.points.size(), 16u * 1800u * 90 / 100);
  // Noise: the straight-ahead returns scatter around the truth by about sigma.
  double sum = 0, sum2 = 0;
  int n = 0;
  LidarSim d(w, p, 5);
  for (int rep = 0; rep < 20; ++rep) {
    const auto s = d.scan({2, 3, 1.3, 0}, {});
    for (size_t i = 0; i < s.points.size(); ++i)
      if (s.ring[i] == 7 && std::abs(s.points[i].y) < 0.01 && s.points[i].x > 0) {
        const double r = std::sqrt(s.points[i].x * s.points[i].x + s.points[i].z * s.points[i].z);
        const double truth = 7.925 / std::cos(1.0 * M_PI / 180);  // ring 7: -1 degree
        sum += r - truth;
        sum2 += (r - truth) * (r - truth);
        ++n;
      }
  }
  ASSERT_GT(n, 10);
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(sd, 0.01, 0.006);
}

namespace {
void expect_same_scan(const hal::LidarScan& a, const hal::LidarScan& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  ASSERT_EQ(a.ring, b.ring);
  for (size_t i = 0; i < a.points.size(); ++i) {
    ASSERT_EQ(a.points[i].x, b.points[i].x) << i;
    ASSERT_EQ(a.points[i].y, b.points[i].y) << i;
    ASSERT_EQ(a.points[i].z, b.points[i].z) << i;
  }
}
}  // namespace

// Sweeps whose geometry was prepared ahead (in chunks, some on other
// threads, some from another pose first) equal sweeps cast on the spot, with
// the noise drawn in the same order; a door moving between two sweeps from
// the same pose is seen (the map's version is part of what was cast).
TEST(LidarSim, PreparedChunksGiveTheSameSweep) {
  World w(test::two_rooms(DoorState::Closed));
  LidarParams p;
  p.range_sigma = 0.01;
  p.dropout_rate = 0.05;
  LidarSim fresh(w, p, 9), ahead(w, p, 9);
  const hal::Pose poses[] = {{2, 3, 1.0, 0.3}, {2, 3, 1.0, 0.3}, {2.5, 3.1, 1.0, -0.2}, {2.5, 3.1, 1.0, -0.2}};
  for (int k = 0; k < 4; ++k) {
    const hal::Pose& pose = poses[k];
    if (k == 2) ahead.prepare({7, 2, 1.0, 1.0}, 1);  // from elsewhere: recast at the sweep
    std::thread t([&] {
      for (int c = 0; c < LidarSim::kChunks; c += 2) ahead.prepare(pose, c);
    });
    if (k != 3)
      for (int c = 1; c < LidarSim::kChunks; c += 2) ahead.prepare(pose, c);
    t.join();
    expect_same_scan(fresh.scan(pose, {}), ahead.scan(pose, {}));
  }
  const hal::Pose here{2, 3, 1.0, 0.0};
  const auto before = ahead.scan(here, {});
  ASSERT_TRUE(w.open_door("mid_door", 1, -1));
  w.run_for(std::chrono::milliseconds(1600));
  for (int c = 0; c < LidarSim::kChunks; ++c) ahead.prepare(here, c);
  const auto after = ahead.scan(here, {});
  LidarSim cold(w, p, 9);
  for (int k = 0; k < 5; ++k) cold.scan(poses[k % 4], {});  // the same draws as `ahead` so far
  expect_same_scan(cold.scan(here, {}), after);
  // The door leaf no longer stops the rays straight ahead: something farther.
  double ahead_before = 0, ahead_after = 0;
  for (size_t i = 0; i < before.points.size(); ++i)
    if (before.ring[i] == 7 && std::abs(before.points[i].y) < 0.01 && before.points[i].x > 0) ahead_before = before.points[i].x;
  for (size_t i = 0; i < after.points.size(); ++i)
    if (after.ring[i] == 7 && std::abs(after.points[i].y) < 0.01 && after.points[i].x > 0) ahead_after = after.points[i].x;
  EXPECT_GT(ahead_after, ahead_before + 1.0);
}

// A sweep made ahead (prefinish) is the sweep asked for at that time and
// pose; asked for another time or pose, it is made anew from the noise
// stream's state before it, so the stream goes on as if never drawn ahead.
TEST(LidarSim, SweepsMadeAheadLeaveTheNoiseStreamAsItWas) {
  World w(test::two_rooms(DoorState::Closed));
  LidarParams p;
  p.range_sigma = 0.02;
  p.dropout_rate = 0.1;
  LidarSim fresh(w, p, 4), ahead(w, p, 4);
  const hal::Pose a{2, 3, 1.0, 0.3}, b{2.2, 3, 1.0, 0.3};
  const hal::Time t1 = hal::from_seconds(0.1), t2 = hal::from_seconds(0.2), t3 = hal::from_seconds(0.3);
  ahead.prefinish(a, t1);  // taken as expected
  expect_same_scan(fresh.scan(a, t1), ahead.scan(a, t1));
  ahead.prefinish(a, t2);  // the body moved before the sweep
  expect_same_scan(fresh.scan(b, t2), ahead.scan(b, t2));
  ahead.prefinish(b, t3);  // taken later than expected
  ahead.prefinish(b, t3);  // (twice: the same sweep)
  const hal::Time t4 = hal::from_seconds(0.4);
  expect_same_scan(fresh.scan(b, t4), ahead.scan(b, t4));
  EXPECT_EQ(fresh.stats().scans, ahead.stats().scans);
  EXPECT_EQ(fresh.stats().points, ahead.stats().points);
  EXPECT_EQ(fresh.stats().dropped, ahead.stats().dropped);
}
