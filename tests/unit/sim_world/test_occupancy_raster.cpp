#include <gtest/gtest.h>

#include "sim_hal/world/occupancy_raster.hpp"

using namespace dvlc::sim;

namespace {
// Two 5x4 rooms side by side, joined by a 1.0 m doorway at x = 5.
Scenario two_rooms(DoorState state, double gap = 1.0) {
  Scenario s;
  s.size = {10, 4};
  s.walls.push_back({{{0, 0}, {10, 0}, {10, 4}, {0, 4}, {0, 0}}, {}});
  s.walls.push_back({{{5, 0}, {5, 1.5}}, {}});
  s.walls.push_back({{{5, 1.5 + gap}, {5, 4}}, {}});
  s.doors.push_back({"d", {5, 1.5}, {5, 1.5 + gap}, state, {}});
  return s;
}
}  // namespace

TEST(OccupancyRaster, StraightPathLength) {
  const OccupancyRaster r(two_rooms(DoorState::Open));
  auto len = r.shortest_path_length({1, 2}, {4, 2}, 0.3, false);
  ASSERT_TRUE(len);
  EXPECT_NEAR(*len, 3.0, 0.15);
}

TEST(OccupancyRaster, ClosedDoorBlocksUnlessOpened) {
  const OccupancyRaster r(two_rooms(DoorState::Closed));
  EXPECT_FALSE(r.shortest_path_length({2, 2}, {8, 2}, 0.3, false));
  auto len = r.shortest_path_length({2, 2}, {8, 2}, 0.3, true);
  ASSERT_TRUE(len);
  EXPECT_GE(*len, 5.9);
  EXPECT_LT(*len, 6.6);
  const OccupancyRaster open(two_rooms(DoorState::Open));
  EXPECT_TRUE(open.shortest_path_length({2, 2}, {8, 2}, 0.3, false));
}

TEST(OccupancyRaster, NarrowGapStopsABigRobot) {
  const OccupancyRaster r(two_rooms(DoorState::Open, 0.6));
  EXPECT_FALSE(r.shortest_path_length({2, 2}, {8, 2}, 0.35, true));
  EXPECT_TRUE(r.shortest_path_length({2, 2}, {8, 2}, 0.15, true));
}

TEST(OccupancyRaster, WallsAreOccupiedAndClearanceIsExact) {
  const OccupancyRaster r(two_rooms(DoorState::Open));
  EXPECT_TRUE(r.occupied(r.cell_of({5.0, 0.5}), false));
  EXPECT_FALSE(r.occupied(r.cell_of({2.5, 2.0}), false));
  // Cell centre (2.05, 0.55): the nearest wall is the one along y = 0.
  EXPECT_NEAR(r.clearance(r.cell_of({2.05, 0.55}), false), 0.55 - 0.075, 1e-4);
}

TEST(OccupancyRaster, LowObjectsCanBeIgnored) {
  Scenario s = two_rooms(DoorState::Open);
  Object box;
  box.name = "crate";
  box.cls = "crate";
  box.position = {2.5, 2};
  box.size = {0.8, 3.6};
  box.height = 0.8;
  s.objects.push_back(box);
  const OccupancyRaster ground(s);
  EXPECT_FALSE(ground.shortest_path_length({1, 2}, {4, 2}, 0.3, false));
  const OccupancyRaster drone(s, {.ignore_objects_below = 1.5});
  EXPECT_TRUE(drone.shortest_path_length({1, 2}, {4, 2}, 0.3, false));
}

TEST(OccupancyRaster, DistanceFieldReachesEveryCellOfAConnectedMap) {
  const OccupancyRaster r(two_rooms(DoorState::Closed));
  const auto f = r.distances_from({1, 1}, 0.3, true);
  EXPECT_EQ(f.reached_count(), r.free_count(0.3, true));
  const auto g = r.distances_from({1, 1}, 0.3, false);
  EXPECT_LT(g.reached_count(), r.free_count(0.3, false));
  EXPECT_NEAR(f.nearest_to(Vec2{8, 2}, 0.1), f.at(Vec2{8, 2}), 0.2);
}

TEST(OccupancyRaster, FloodFillMatchesDijkstraReach) {
  const OccupancyRaster r(two_rooms(DoorState::Closed));
  for (bool open : {false, true}) {
    const auto a = r.distances_from({1, 1}, 0.3, open);
    const auto b = r.reachable_from({1, 1}, 0.3, open);
    EXPECT_EQ(a.reached_count(), b.reached_count());
  }
}
