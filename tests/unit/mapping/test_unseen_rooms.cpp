#include <gtest/gtest.h>

#include <cmath>

#include "onboard/exploration/unseen_rooms.hpp"
#include "tests/unit/mapping/synthetic_maps.hpp"

namespace dvlc::onboard {
namespace {

using testing::closed_room;
using testing::door_v;
using testing::make_grid;

// Two mapped rooms, 4 x 4 m and 5 x 4 m, joined by a 1 m doorway at x = 5:
// no frontier left, but only the left one has been looked at.
GridMap two_rooms() {
  GridMap g = make_grid(12, 8);
  closed_room(g, 1, 1, 5, 5);
  closed_room(g, 5, 1, 10, 5);
  door_v(g, 5, 2.5, 3.5);
  return g;
}

TEST(UnseenRooms, ARoomMappedButNotLookedIntoGetsAViewpointInItsOpenMiddle) {
  const GridMap g = two_rooms();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  ASSERT_EQ(seg.rooms.size(), 2u);
  const int left = seg.label_at(g, g.to_cell(3, 3)), right = seg.label_at(g, g.to_cell(7.5, 3));
  const auto u = unseen_rooms(g, seg, {{3.0, 3.0}}, 0.8, 1.2);
  ASSERT_EQ(u.size(), 1u);
  EXPECT_EQ(u[0].room_id, right);
  const hal::Vec2 p = u[0].viewpoint;
  EXPECT_EQ(seg.label_at(g, g.to_cell(p.x, p.y)), right);
  EXPECT_EQ(g.at_world(p.x, p.y), Cell::Free);
  // Well inside, nearest the room's centroid.
  EXPECT_GE(p.x, 5.0 + 1.2 - 0.1);
  EXPECT_LE(p.x, 10.0 - 1.2 + 0.1);
  EXPECT_GE(p.y, 1.0 + 1.2 - 0.1);
  EXPECT_LE(p.y, 5.0 - 1.2 + 0.1);
  EXPECT_LT(std::hypot(p.x - 7.5, p.y - 3.0), 0.5);  // nearest the centroid
  (void)left;
}

TEST(UnseenRooms, ADescriptionFromTheDoorwayDoesNotCountAsLookingIn) {
  const GridMap g = two_rooms();
  const RoomSegmentation seg = segment_rooms(g, RoomSegConfig{});
  // In the doorway, and just past it: neither is inside the right room.
  EXPECT_EQ(unseen_rooms(g, seg, {{5.0, 3.0}, {5.3, 3.0}}, 0.8, 1.2).size(), 2u);
  // From inside both: nothing left to look at.
  EXPECT_TRUE(unseen_rooms(g, seg, {{3.0, 3.0}, {8.0, 2.5}}, 0.8, 1.2).empty());
  // Rooms with no free cell that far from the other room are left out.
  EXPECT_TRUE(unseen_rooms(g, seg, {}, 0.8, 6.0).empty());
}

}  // namespace
}  // namespace dvlc::onboard
