#include <gtest/gtest.h>

#include <numbers>
#include <vector>

#include "onboard/mapping/occupancy_mapper.hpp"
#include "tests/unit/mapping/synthetic_maps.hpp"

namespace dvlc::onboard {
namespace {

GridSpec spec10x10() {
  GridSpec s;
  s.resolution = 0.1;
  s.width = 100;
  s.height = 100;
  return s;
}

// Points on a wall at world x = wall_x, seen by a sensor at (sx, 5.05, 0.5)
// looking along +x (yaw 0), heights 0.2..1.0 m above the floor.
hal::LidarScan wall_scan(double sx, double wall_x) {
  hal::LidarScan scan;
  for (int i = -10; i <= 10; ++i)
    for (int k = 0; k < 5; ++k)
      scan.points.push_back({static_cast<float>(wall_x - sx), static_cast<float>(i * 0.05f),
                             static_cast<float>(-0.3 + 0.2 * k)});
  return scan;
}

TEST(OccupancyMapper, WallAtKnownDistance) {
  MapperConfig cfg;
  cfg.point_stride = 1;
  OccupancyMapper m(spec10x10(), cfg);
  m.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});
  const GridMap& g = m.grid();
  EXPECT_EQ(g.at({50, 50}), Cell::Occupied);
  for (int x = 21; x < 50; ++x) EXPECT_EQ(g.at({x, 50}), Cell::Free) << x;
  EXPECT_EQ(g.at({51, 50}), Cell::Unknown);
  EXPECT_EQ(g.at({60, 50}), Cell::Unknown);
  EXPECT_EQ(g.at({30, 80}), Cell::Unknown);
  EXPECT_EQ(m.own_at({50, 50}), Cell::Occupied);
  EXPECT_GT(m.memory_bytes(), 0u);
  EXPECT_EQ(m.stats().scans, 1u);
}

TEST(OccupancyMapper, YawRotatesTheScan) {
  OccupancyMapper m(spec10x10(), MapperConfig{});
  // Sensor facing +y (yaw 90 deg): a point 3 m ahead lands at y + 3.
  hal::LidarScan scan;
  scan.points.push_back({3.0f, 0.0f, 0.0f});
  m.insert_scan(scan, {5.05, 2.05, 0.5, std::numbers::pi / 2});
  EXPECT_EQ(m.grid().at_world(5.05, 5.05), Cell::Occupied);
  EXPECT_EQ(m.grid().at_world(5.05, 4.0), Cell::Free);
  EXPECT_EQ(m.grid().at_world(8.05, 2.05), Cell::Unknown);
}

TEST(OccupancyMapper, ObstacleOutsideTheBandIsNotAWall) {
  OccupancyMapper m(spec10x10(), MapperConfig{});
  hal::LidarScan scan;
  scan.points.push_back({3.0f, 0.0f, -0.45f});  // the floor (z = 0.05) three metres ahead
  m.insert_scan(scan, {2.05, 5.05, 0.5, 0.0});
  EXPECT_NE(m.grid().at_world(5.05, 5.05), Cell::Occupied);
  EXPECT_EQ(m.grid().at_world(4.0, 5.05), Cell::Free);
}

TEST(OccupancyMapper, LongRaysAreCutFreeAtMaxRange) {
  MapperConfig cfg;
  cfg.max_range = 3.0;
  OccupancyMapper m(spec10x10(), cfg);
  hal::LidarScan scan;
  scan.points.push_back({6.0f, 0.0f, 0.0f});
  m.insert_scan(scan, {1.05, 5.05, 0.5, 0.0});
  EXPECT_EQ(m.grid().at_world(3.5, 5.05), Cell::Free);
  EXPECT_EQ(m.grid().at_world(7.05, 5.05), Cell::Unknown);  // the far endpoint is not an obstacle
  EXPECT_EQ(m.grid().at_world(5.5, 5.05), Cell::Unknown);
}

TEST(OccupancyMapper, DeltaCarriesOwnChangesOnce) {
  OccupancyMapper m(spec10x10(), MapperConfig{});
  m.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});
  const MapDeltaMsg d = m.take_delta();
  const auto cells = decode_delta(d);
  ASSERT_FALSE(cells.empty());
  for (const auto& [i, v] : cells) EXPECT_EQ(m.grid().cells()[i], v);
  const GridMap& g = m.grid();
  EXPECT_EQ(d.cell_count, static_cast<uint32_t>(std::count_if(g.cells().begin(), g.cells().end(),
                                                              [](Cell c) { return c != Cell::Unknown; })));
  EXPECT_TRUE(m.take_delta().rle.empty());
  // The same scan again changes nothing.
  m.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});
  EXPECT_TRUE(m.take_delta().rle.empty());
}

TEST(OccupancyMapper, FusionRules) {
  OccupancyMapper a(spec10x10(), MapperConfig{});
  a.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});
  a.take_delta();
  const GridMap& g = a.grid();
  const uint32_t own_occ = static_cast<uint32_t>(g.index({50, 50}));
  const uint32_t own_free = static_cast<uint32_t>(g.index({30, 50}));
  const uint32_t unknown1 = static_cast<uint32_t>(g.index({70, 70}));
  const uint32_t unknown2 = static_cast<uint32_t>(g.index({71, 70}));
  a.fuse(encode_delta({{own_occ, Cell::Free}, {own_free, Cell::Occupied}, {unknown1, Cell::Free},
                       {unknown2, Cell::Occupied}}));
  EXPECT_EQ(g.cells()[own_occ], Cell::Occupied);   // teammates' free never clears own occupied
  EXPECT_EQ(g.cells()[own_free], Cell::Occupied);  // teammates' occupied wins
  EXPECT_EQ(g.cells()[unknown1], Cell::Free);      // free fills unknown
  EXPECT_EQ(g.cells()[unknown2], Cell::Occupied);
  EXPECT_EQ(a.own_at({30, 50}), Cell::Free);
  // Fused cells are not echoed back in our own delta.
  EXPECT_TRUE(a.take_delta().rle.empty());
  // Indices beyond the grid are ignored.
  a.fuse(encode_delta({{1000000, Cell::Occupied}}));
  // A door just opened: the disc becomes free even where a teammate said occupied.
  a.clear_disc(g.to_world({30, 50}), 0.25);
  EXPECT_EQ(g.cells()[own_free], Cell::Free);
  a.clear_disc(g.to_world({50, 50}), 0.15);
  EXPECT_EQ(g.at({50, 50}), Cell::Free);
  EXPECT_FALSE(a.take_delta().rle.empty());
}

// A door opened: the disc is cleared, but a wall end inside it that the LiDAR
// still hits is an obstacle again at the next sweep (a clamped-free clear
// kept it free for good and a base drove into it for 800 s).
TEST(OccupancyMapper, ClearedDiscIsReoccupiedByTheNextHit) {
  MapperConfig cfg;
  cfg.point_stride = 1;
  OccupancyMapper m(spec10x10(), cfg);
  for (int i = 0; i < 30; ++i) m.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});  // clamped occupied
  ASSERT_EQ(m.grid().at({50, 50}), Cell::Occupied);
  m.clear_disc(m.grid().to_world({50, 50}), 0.3);
  EXPECT_EQ(m.grid().at({50, 50}), Cell::Free);
  m.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});
  EXPECT_EQ(m.grid().at({50, 50}), Cell::Occupied);
}

// A strip along a wall: the cells within its half width of the segment are
// free (every level), the rest of the wall is left as it was, and the change
// goes out in the delta.
TEST(OccupancyMapper, ClearedStripFreesOnlyTheSegmentsCells) {
  MapperConfig cfg;
  cfg.point_stride = 1;
  OccupancyMapper m(spec10x10(), cfg);
  for (int i = 0; i < 30; ++i) m.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});
  const GridMap& g = m.grid();
  std::vector<int> wall;
  for (int y = 0; y < 100; ++y)
    if (g.at({50, y}) == Cell::Occupied) wall.push_back(y);
  ASSERT_GE(wall.size(), 8u);
  (void)m.take_delta();
  // The middle of the wall, from y 4.8 to y 5.3 on x = 5.05.
  m.clear_strip({5.05, 4.8}, {5.05, 5.3}, 0.15);
  for (int y : wall) {
    const double wy = g.to_world({50, y}).y;
    if (wy > 4.8 + 1e-9 && wy < 5.3 - 1e-9) {
      EXPECT_EQ(g.at({50, y}), Cell::Free) << "y " << wy;
    } else if (wy < 4.8 - 0.15 || wy > 5.3 + 0.15) {
      EXPECT_EQ(g.at({50, y}), Cell::Occupied) << "y " << wy;
    }
  }
  EXPECT_FALSE(m.take_delta().rle.empty());
}

// An obstacle felt by the body goes on the map as occupied, and out in the
// delta to the teammates.
TEST(OccupancyMapper, MarkedObstacleIsOccupiedAndShared) {
  MapperConfig cfg;
  cfg.point_stride = 1;
  OccupancyMapper m(spec10x10(), cfg);
  m.insert_scan(wall_scan(2.05, 5.03), {2.05, 5.05, 0.5, 0.0});
  (void)m.take_delta();
  ASSERT_EQ(m.grid().at({35, 50}), Cell::Free);
  m.mark_obstacle(m.grid().to_world({35, 50}));
  EXPECT_EQ(m.grid().at({35, 50}), Cell::Occupied);
  EXPECT_EQ(m.own_at({35, 50}), Cell::Occupied);
  EXPECT_FALSE(m.take_delta().rle.empty());
  m.mark_obstacle({-5.0, 3.0});  // off the map: ignored
  // Forgotten again: free, and shared as such.
  (void)m.take_delta();
  m.unmark_obstacle(m.grid().to_world({35, 50}));
  EXPECT_EQ(m.grid().at({35, 50}), Cell::Free);
  EXPECT_EQ(m.grid().at({50, 50}), Cell::Occupied) << "only the marked cell";
  EXPECT_FALSE(m.take_delta().rle.empty());
  m.unmark_obstacle({-5.0, 3.0});  // off the map: ignored
}

TEST(OccupancyMapper, HouseScanMapsTheHall) {
  const GridMap truth = testing::house_truth();
  OccupancyMapper m(truth.spec(), MapperConfig{});
  const hal::Pose pose{12.05, 8.05, 0.5, 0.3};
  m.insert_scan(testing::ring_scan(truth, pose), pose);
  const GridMap& g = m.grid();
  int agree = 0, wrong = 0;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const Cell c = g.at({x, y});
      if (c == Cell::Unknown) continue;
      // Ray casting may mark a wall face cell differently; count only clear disagreements.
      if (c == truth.at({x, y}))
        ++agree;
      else
        ++wrong;
    }
  EXPECT_GT(agree, 8000);  // most of the 8 x 16 m hall
  EXPECT_LT(wrong, agree / 50);
  EXPECT_EQ(g.at_world(12.05, 8.05), Cell::Free);
  EXPECT_EQ(g.at_world(15.95, 2.0), Cell::Occupied);
}

}  // namespace
}  // namespace dvlc::onboard
