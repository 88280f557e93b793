#include <gtest/gtest.h>

#include <cmath>

#include "onboard/mapping/room_segmentation.hpp"
#include "tests/unit/mapping/synthetic_maps.hpp"

namespace dvlc::onboard {
namespace {

using testing::closed_room;
using testing::door_h;
using testing::door_v;
using testing::fill_world;
using testing::make_grid;

// A 4 x 4 m room and a 5 x 4 m room side by side, a 1 m door in the shared wall at x = 5.
GridMap two_rooms_with_door() {
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  closed_room(g, 5, 1, 10, 5);
  door_v(g, 5, 2.5, 3.5);  // a 1 m door in the shared wall
  return g;
}

TEST(RoomSegmentation, TwoRoomsJoinedByADoorAreTwoRegions) {
  GridMap g = two_rooms_with_door();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  ASSERT_EQ(seg.rooms.size(), 2u);
  const int left = seg.label_at(g, g.to_cell(3, 3)), right = seg.label_at(g, g.to_cell(7.5, 3));
  EXPECT_GE(left, 0);
  EXPECT_GE(right, 0);
  EXPECT_NE(left, right);
  // Each region covers its own room up to the walls, and only it.
  EXPECT_EQ(seg.label_at(g, g.to_cell(1.2, 1.2)), left);
  EXPECT_EQ(seg.label_at(g, g.to_cell(4.85, 4.85)), left);
  EXPECT_EQ(seg.label_at(g, g.to_cell(9.85, 1.2)), right);
  EXPECT_EQ(seg.label_at(g, g.to_cell(0.5, 0.5)), -1);  // unknown
  const RoomRegion& l = seg.rooms[static_cast<size_t>(left)];
  EXPECT_NEAR(l.area_m2, 16.0, 1.5);
  EXPECT_NEAR(l.centroid.x, 3.0, 0.2);
  EXPECT_NEAR(l.centroid.y, 3.0, 0.2);
  EXPECT_LE(l.max_x, g.to_cell(5.1, 0).x);  // does not spill through the door
}

// A found object's place lies on the object, in cells the map holds as
// occupied, which no region labels: its room is the nearest labelled cell's,
// on its own side of the wall; nothing beyond the radius.
TEST(RoomSegmentation, LabelNearGivesTheRoomBesideAnOccupiedCell) {
  GridMap g = two_rooms_with_door();
  for (int x = 42; x <= 44; ++x)
    for (int y = 30; y <= 32; ++y) g.set({x, y}, Cell::Occupied);  // a crate at (4.3, 3.1), 0.6 m from the wall
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  const int left = seg.label_at(g, g.to_cell(3, 3)), right = seg.label_at(g, g.to_cell(7.5, 3));
  ASSERT_GE(left, 0);
  ASSERT_NE(left, right);
  const CellIndex crate = g.to_cell(4.35, 3.15);
  EXPECT_EQ(seg.label_at(g, crate), -1);
  EXPECT_EQ(seg.label_near(g, crate, 0.5), left);
  EXPECT_EQ(seg.label_near(g, g.to_cell(3, 3), 0.5), left) << "a labelled cell is its own";
  // On the shared wall, nearer the left room's side than the right's.
  const CellIndex wall = g.to_cell(4.95, 1.55);
  EXPECT_EQ(seg.label_at(g, wall), -1);
  EXPECT_EQ(seg.label_near(g, wall, 0.5), left);
  EXPECT_EQ(seg.label_near(g, g.to_cell(5.15, 1.55), 0.5), right);
  // Outside the building, farther than the radius from any room.
  EXPECT_EQ(seg.label_near(g, g.to_cell(11.5, 7.5), 0.5), -1);
}

// From a doorway a panorama shows both rooms: each photo belongs to the
// region its first metre lies in; along the wall it meets the wall at once
// and is the doorway's own (no region).
TEST(RoomSegmentation, RegionAheadOfAPhotoFromADoorway) {
  GridMap g = two_rooms_with_door();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  const int left = seg.label_at(g, g.to_cell(3, 3)), right = seg.label_at(g, g.to_cell(7.5, 3));
  ASSERT_NE(left, right);
  constexpr double kPi = 3.14159265358979323846;
  const hal::Vec2 door{5.0, 3.0};
  EXPECT_EQ(seg.region_ahead(g, door, 0.0, 1.0), right);
  EXPECT_EQ(seg.region_ahead(g, door, kPi, 1.0), left);
  EXPECT_EQ(seg.region_ahead(g, {3.0, 3.0}, kPi / 2, 1.0), left) << "inside a room every photo is its own";
  // Facing a wall 0.3 m away: the cell before it, in the room.
  EXPECT_EQ(seg.region_ahead(g, {3.0, 4.6}, kPi / 2, 1.0), left);
  // Short reach from the door's middle: still the doorway's cells.
  EXPECT_EQ(seg.region_ahead(g, door, 0.0, 0.05), seg.label_at(g, g.to_cell(door.x, door.y)));
}

TEST(RoomSegmentation, WellInsideOnlyAwayFromTheDoorway) {
  GridMap g = two_rooms_with_door();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  ASSERT_EQ(seg.rooms.size(), 2u);
  const int left = seg.label_at(g, g.to_cell(3, 3)), right = seg.label_at(g, g.to_cell(7.5, 3));
  EXPECT_TRUE(seg.well_inside(g, g.to_cell(3, 3), left, 0.8));
  EXPECT_FALSE(seg.well_inside(g, g.to_cell(3, 3), right, 0.8));  // another room's cell
  // In the doorway the other room's free cells are within reach: not entered.
  const CellIndex door = g.to_cell(5.0, 3.0);
  const int at_door = seg.label_at(g, door);
  if (at_door >= 0) {
    EXPECT_FALSE(seg.well_inside(g, door, at_door, 0.8));
  }
  const CellIndex near_door = g.to_cell(5.35, 3.0);
  EXPECT_FALSE(seg.well_inside(g, near_door, right, 0.8));
  // Beside the wall (not the door) the other side's cells are behind a wall,
  // but within the margin: the test is deliberately conservative.
  EXPECT_TRUE(seg.well_inside(g, g.to_cell(7.5, 3.0), right, 0.8));
  // Close to the shared wall, away from the door: the room next door is
  // within the margin but behind the wall, so the robot is inside its room
  // (a 4 m wide garage had no such cell left near its walls before).
  EXPECT_TRUE(seg.well_inside(g, g.to_cell(4.55, 1.5), left, 0.8));
  // The same distance from the wall, in front of the doorway: in sight.
  EXPECT_FALSE(seg.well_inside(g, g.to_cell(4.55, 3.0), left, 0.8));
  EXPECT_FALSE(seg.well_inside(g, g.to_cell(0.5, 0.5), -1, 0.8));  // unknown
}

// Looking again from elsewhere: the nearest well-inside cell to the door
// that is farther than the given distance from the places already looked
// from; none when the room has no such cell.
TEST(RoomSegmentation, NearestWellInsideAvoidsPlacesLookedFrom) {
  GridMap g = two_rooms_with_door();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  const int right = seg.label_at(g, g.to_cell(7.5, 3));
  const RoomRegion& r = seg.rooms[static_cast<size_t>(right)];
  const CellIndex from = g.to_cell(4.5, 3.0);  // outside, before the door
  const auto first = seg.nearest_well_inside(g, r, from, 0.8, false);
  ASSERT_TRUE(first.has_value());
  const hal::Vec2 at = g.to_world(*first);
  EXPECT_LT(at.x, 6.5) << "just inside the door";
  const auto again = seg.nearest_well_inside(g, r, from, 0.8, false, {at}, 2.0);
  ASSERT_TRUE(again.has_value());
  const hal::Vec2 other = g.to_world(*again);
  EXPECT_GT(std::hypot(other.x - at.x, other.y - at.y), 2.0);
  EXPECT_EQ(seg.label_at(g, *again), right);
  EXPECT_TRUE(seg.well_inside(g, *again, right, 0.8));
  // The whole 5 x 4 m room within 4 m of its middle: nowhere else to look.
  EXPECT_FALSE(seg.nearest_well_inside(g, r, from, 0.8, false, {{7.5, 3.0}}, 4.0).has_value());
}

TEST(RoomSegmentation, AWideOpeningJoinsRooms) {
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  closed_room(g, 5, 1, 10, 5);
  door_v(g, 5, 1.5, 4.5);  // 3 m: wider than door_width
  EXPECT_EQ(segment_rooms(g, RoomSegConfig{}).rooms.size(), 1u);
}

TEST(RoomSegmentation, SmallBlobsAreNotRooms) {
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 2.6, 2.6);  // 1.6 x 1.6 m < 3 m^2
  EXPECT_TRUE(segment_rooms(g, RoomSegConfig{}).rooms.empty());
}

// A garage whose car leaves only strips about 1 m wide around it: no disc
// of the door width fits anywhere, but it is a room all the same (the
// garage the mission asks for was never a region, so never checked), and
// the office it opens into stays a room of its own.
TEST(RoomSegmentation, RoomNoWiderThanADoorwayAnywhereIsStillARegion) {
  GridMap g = make_grid(12, 10);
  closed_room(g, 1, 1, 7, 5);  // the garage, 6 x 4 m
  closed_room(g, 1, 5, 7, 9);  // the office above it
  door_h(g, 5, 4.5, 5.5);      // a 1 m door between them
  fill_world(g, 2.0, 2.1, 6.0, 3.9, Cell::Occupied);  // the car: 1.0 m strips around it
  RoomSegConfig cfg;
  cfg.narrow_regions = true;
  EXPECT_EQ(segment_rooms(g, RoomSegConfig{}).label_at(g, g.to_cell(4.0, 4.5)), -1) << "only when asked for";
  const RoomSegmentation seg = segment_rooms(g, cfg);
  const int garage = seg.label_at(g, g.to_cell(4.0, 4.5));
  const int office = seg.label_at(g, g.to_cell(4.0, 7.0));
  ASSERT_GE(garage, 0) << "the strips around the car are no region";
  ASSERT_GE(office, 0);
  EXPECT_NE(garage, office);
  // The strip on the far side of the car belongs to a garage region too,
  // and no garage region reaches into the office.
  EXPECT_GE(seg.label_at(g, g.to_cell(4.0, 1.5)), 0);
  EXPECT_NE(seg.label_at(g, g.to_cell(4.0, 1.5)), office);
  for (int y = g.to_cell(0, 5.5).y; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x)
      if (seg.label_at(g, {x, y}) >= 0) {
        EXPECT_EQ(seg.label_at(g, {x, y}), office) << x << "," << y;
      }
  // A robot in the strip away from the door has entered the garage.
  EXPECT_TRUE(seg.well_inside(g, g.to_cell(2.0, 4.5), garage, 0.8));
  EXPECT_FALSE(seg.well_inside(g, g.to_cell(5.0, 4.8), garage, 0.8)) << "in front of the door";
}

// Free rays fanning out into the unknown (one cell wide) seed no region.
TEST(RoomSegmentation, RayFingersAreNoRegion) {
  GridMap g = make_grid(12, 10);
  closed_room(g, 1, 1, 5, 5);
  door_v(g, 5, 2.5, 3.5);
  for (int k = -4; k <= 4; ++k) {  // rays from the doorway into the unknown
    const double a = k * 0.08;
    for (double d = 0; d < 6.0; d += 0.05) {
      const CellIndex c = g.to_cell(5.1 + d * std::cos(a), 3.0 + d * std::sin(a));
      if (g.in_bounds(c)) g.set(c, Cell::Free);
    }
  }
  RoomSegConfig cfg;
  cfg.narrow_regions = true;
  const RoomSegmentation seg = segment_rooms(g, cfg);
  EXPECT_EQ(seg.rooms.size(), 1u);
  EXPECT_EQ(seg.label_at(g, g.to_cell(9.0, 3.0)), -1);
}

TEST(RoomSegmentation, HouseHasFiveRooms) {
  const GridMap g = testing::house_truth();
  EXPECT_EQ(segment_rooms(g, RoomSegConfig{}).rooms.size(), 5u);
}

TEST(RoomSegmentation, DescriptionsAttachToTheirRoom) {
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  closed_room(g, 5, 1, 10, 5);
  door_v(g, 5, 2.5, 3.5);
  RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  ASSERT_EQ(seg.rooms.size(), 2u);
  attach_descriptions(g, seg,
                      {{{2.0, 2.0}, "kitchen with a fridge"}, {{3.0, 3.0}, "kitchen, centre"}, {{8, 3}, "a bedroom"}});
  EXPECT_EQ(seg.rooms[static_cast<size_t>(seg.label_at(g, g.to_cell(3, 3)))].description, "kitchen, centre");
  EXPECT_EQ(seg.rooms[static_cast<size_t>(seg.label_at(g, g.to_cell(8, 3)))].description, "a bedroom");
  RoomSegmentation seg2 = segment_rooms(g, RoomSegConfig{});
  attach_descriptions(g, seg2, {{{11.0, 3.0}, "outside, east"}});
  EXPECT_EQ(seg2.rooms[static_cast<size_t>(seg2.label_at(g, g.to_cell(8, 3)))].description, "outside, east");
  // One view from outside describes one room, the nearest: not the far one too.
  EXPECT_EQ(seg2.rooms[static_cast<size_t>(seg2.label_at(g, g.to_cell(3, 3)))].description, "");
}

}  // namespace
}  // namespace dvlc::onboard
