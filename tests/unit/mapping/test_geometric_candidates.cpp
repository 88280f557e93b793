#include <gtest/gtest.h>

#include "onboard/exploration/geometric_candidates.hpp"
#include "tests/unit/mapping/synthetic_maps.hpp"

namespace dvlc::onboard {
namespace {

using testing::closed_room;
using testing::door_v;
using testing::fill_world;
using testing::make_grid;

// A 4 x 4 m explored room with a 1 m doorway in its east wall (x = 5,
// y 2.5..3.5); through it a strip of free floor was seen, beyond is unknown.
GridMap room_with_doorway() {
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  door_v(g, 5, 2.5, 3.5);
  fill_world(g, 5.1, 2.2, 5.8, 3.8, Cell::Free);
  return g;
}

double dist_to_unknown(const GridMap& g, hal::Vec2 p) {
  double best = 1e9;
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (g.at({x, y}) == Cell::Unknown) {
        const hal::Vec2 q = g.to_world({x, y});
        best = std::min(best, std::hypot(q.x - p.x, q.y - p.y));
      }
  return best;
}

TEST(GeometricCandidates, OneDoorwayGivesOneCandidateExtendedBeyondIt) {
  const GridMap g = room_with_doorway();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  ASSERT_EQ(seg.rooms.size(), 1u);
  const auto k = extract_geometric_candidates(g, seg, CandidateConfig{});
  ASSERT_EQ(k.size(), 1u);
  const Candidate& c = k[0];
  EXPECT_EQ(c.id, 0);
  EXPECT_FALSE(c.semantic);
  EXPECT_EQ(c.room_id, 0);
  EXPECT_NEAR(c.raw.x, 5.0, 0.2);  // at the doorway
  EXPECT_NEAR(c.raw.y, 3.0, 0.1);
  EXPECT_GT(c.position.x, 5.1);  // extended out through it
  EXPECT_LT(c.position.x, 5.9);  // but not into the unknown
  EXPECT_NEAR(c.position.y, 3.0, 0.3);
  EXPECT_EQ(g.at_world(c.position.x, c.position.y), Cell::Free);
  EXPECT_LT(dist_to_unknown(g, c.position), dist_to_unknown(g, c.raw));
}

TEST(GeometricCandidates, ExtensionFollowsAlpha) {
  const GridMap g = room_with_doorway();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  CandidateConfig cfg;
  cfg.alpha = 0.2;
  const auto near = extract_geometric_candidates(g, seg, cfg);
  cfg.alpha = 0.9;
  const auto far = extract_geometric_candidates(g, seg, cfg);
  ASSERT_EQ(near.size(), 1u);
  ASSERT_EQ(far.size(), 1u);
  EXPECT_LT(near[0].position.x + 0.3, far[0].position.x);
}

TEST(GeometricCandidates, NarrowOrMissingOpeningsGiveNothing) {
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  const RoomSegmentation closed = segment_rooms(g, RoomSegConfig{});
  EXPECT_TRUE(extract_geometric_candidates(g, closed, CandidateConfig{}).empty());
  door_v(g, 5, 2.8, 3.2);  // 0.4 m < g_min
  fill_world(g, 5.1, 2.2, 5.8, 3.8, Cell::Free);
  EXPECT_TRUE(extract_geometric_candidates(g, segment_rooms(g, RoomSegConfig{}), CandidateConfig{}).empty());
}

TEST(GeometricCandidates, GapWithoutExteriorFreeSpaceIsNoise) {
  // A hole in the wall map (unobserved wall) with unknown space behind it.
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  fill_world(g, 4.9, 2.5, 5.2, 3.5, Cell::Unknown);
  EXPECT_TRUE(extract_geometric_candidates(g, segment_rooms(g, RoomSegConfig{}), CandidateConfig{}).empty());
}

TEST(GeometricCandidates, DoorBetweenTwoKnownRoomsIsDropped) {
  // Two explored rooms joined by a short 0.9 m passage between their walls:
  // the passage is free space outside both regions, but it leads nowhere new.
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  closed_room(g, 5.6, 1, 10, 5);
  fill_world(g, 4.9, 2.5, 5.7, 3.5, Cell::Free);
  testing::wall_h(g, 2.4, 5, 5.6);
  testing::wall_h(g, 3.6, 5, 5.6);
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  ASSERT_EQ(seg.rooms.size(), 2u);
  EXPECT_TRUE(extract_geometric_candidates(g, seg, CandidateConfig{}).empty());
  // A doorway out of the far room, with floor seen beyond it: only that one counts.
  door_v(g, 10, 2.5, 3.5);
  fill_world(g, 10.1, 2.2, 10.8, 3.8, Cell::Free);
  const auto k = extract_geometric_candidates(g, segment_rooms(g, RoomSegConfig{}), CandidateConfig{});
  ASSERT_EQ(k.size(), 1u);
  EXPECT_NEAR(k[0].raw.x, 10.0, 0.2);
  EXPECT_GT(k[0].position.x, 10.1);
}

TEST(GeometricCandidates, PartialHouseOffersTheUnexploredDoors) {
  const GridMap g = testing::house_partial();
  const auto k = extract_geometric_candidates(g, segment_rooms(g, RoomSegConfig{}), CandidateConfig{});
  // Doors at x = 16 (y 6..7 and 12..13) lead east into unknown.
  int at_east_doors = 0;
  for (const Candidate& c : k)
    if (std::abs(c.raw.x - 16.0) < 0.3 && ((c.raw.y > 6 && c.raw.y < 7) || (c.raw.y > 12 && c.raw.y < 13)))
      ++at_east_doors;
  EXPECT_GE(at_east_doors, 2);
  for (const Candidate& c : k) EXPECT_GT(c.position.x, 15.0) << c.position.x << "," << c.position.y;
}

TEST(GeometricCandidates, FuseKeepsOnlyDistantReceived) {
  std::vector<Candidate> local(2), recv(3);
  local[0].position = {1, 1};
  local[1].position = {5, 5};
  recv[0].position = {1.5, 1};  // within tau_dist of local[0]
  recv[1].position = {9, 9};
  recv[2].position = {9.5, 9};  // within tau_dist of the accepted recv[1]
  recv[1].source_robot = 2;
  const auto k = fuse_candidates(local, recv, 1.0);
  ASSERT_EQ(k.size(), 3u);
  EXPECT_EQ(k[2].source_robot, 2);
  for (size_t i = 0; i < k.size(); ++i) EXPECT_EQ(k[i].id, static_cast<int>(i));
}

TEST(FrontierCandidates, FindsTheBorderOfTheKnown) {
  GridMap g = make_grid(12, 8);
  fill_world(g, 2, 2, 6, 6, Cell::Free);
  const auto k = frontier_candidates(g, CandidateConfig{});
  ASSERT_FALSE(k.empty());
  for (const Candidate& c : k) {
    EXPECT_GT(c.raw.x, 1.9);
    EXPECT_LT(c.raw.x, 6.1);
  }
  GridMap closed = make_grid(12, 8);
  closed_room(closed, 1, 1, 5, 5);
  EXPECT_TRUE(frontier_candidates(closed, CandidateConfig{}).empty());
}

TEST(ExpectedCoverage, DoorwayIntoUnknownBeatsAClosedRoom) {
  GridMap closed = make_grid(12, 8);
  closed_room(closed, 1, 1, 5, 5);
  const GridMap open = room_with_doorway();
  const double in_closed = expected_coverage(closed, {3, 3}, 4.0);
  const double at_door = expected_coverage(open, {5.3, 3.0}, 4.0);
  EXPECT_EQ(in_closed, 0.0);
  EXPECT_GT(at_door, 100.0);
  EXPECT_GT(at_door, expected_coverage(open, {1.5, 1.5}, 4.0));
}

}  // namespace
}  // namespace dvlc::onboard
