#include <gtest/gtest.h>

#include <cmath>

#include "hal/object_vocabulary.hpp"
#include "sim_hal/sensors/camera_sim.hpp"
#include "sim_hal/sensors/topdown_renderer.hpp"
#include "sim_hal/world/world.hpp"
#include "tests/unit/sim_sensors/test_worlds.hpp"

using namespace dvlc;
using namespace dvlc::sim;

namespace {
hal::Rgb px(const hal::Image& img, int u, int v) {
  const uint8_t* p = img.at(u, v);
  return {p[0], p[1], p[2]};
}
hal::CameraInfo front(double mount = 0) { return CameraSim::standard_rig(mount)[0]; }
}  // namespace

// A sofa 1 x 1 m centred 4 m ahead: its front face at 3.5 m spans +-8.13 degrees,
// i.e. columns 159.5 -+ 160 tan(8.13) = 137..182 of a 320-wide 90-degree camera.
TEST(CameraSim, ObjectClassColourInTheExpectedColumnsAndIds) {
  Scenario s = test::box_room();
  s.objects.push_back(test::make_object("sofa_1", "sofa", {6, 3}, {1, 1}, 0.9));
  World w(s);
  CameraParams p;
  p.labels = false;
  CameraSim cam(w, p);
  hal::Image img;
  InstanceImage ids;
  cam.render({2, 3, 1.0, 0}, front(), img, &ids);
  ASSERT_EQ(img.width, 320);
  ASSERT_EQ(img.height, 240);
  const hal::Rgb sofa = hal::find_object_class("sofa")->colour;
  const int row = 142;  // z = 0.5 m on the front face
  for (int u = 139; u <= 180; ++u) {
    EXPECT_EQ(px(img, u, row), sofa) << u;
    EXPECT_EQ(ids.at(u, row), kObjectIdBase + 0) << u;
  }
  for (int u : {0, 50, 120, 132, 188, 200, 319}) {
    EXPECT_NE(px(img, u, row), sofa) << u;
    EXPECT_NE(ids.at(u, row), kObjectIdBase + 0) << u;
  }
  // Seen from above: the top face continues the object up to z = 0.9 at the
  // back edge (4.5 m), row 119.5 + 160 * 0.1 / 4.5 = 123.
  EXPECT_EQ(px(img, 160, 124), sofa);
  EXPECT_NE(px(img, 160, 121), sofa);
  // The same object from the other side: a camera looking -x from (9, 3).
  hal::Image back;
  cam.render({9, 3, 1.0, M_PI}, front(), back, &ids);
  EXPECT_EQ(px(back, 160, 142), sofa);
  // Floor below, ceiling above: instance 0 and never a reserved colour.
  EXPECT_EQ(ids.at(160, 239), 0);
  EXPECT_EQ(ids.at(160, 0), 0);
}

TEST(CameraSim, WallsFloorsAndCeilingsNeverUseAReservedColour) {
  World w(test::two_rooms(DoorState::Open));
  CameraSim cam(w);
  for (int room = -1; room < 12; ++room)
    for (double d = 0.1; d < 40; d *= 1.3)
      for (double facing : {0.0, 0.5, 1.0}) {
        const hal::Rgb c = cam.wall_colour(room, d, facing), f = cam.floor_colour(room, d);
        EXPECT_FALSE(hal::is_reserved_colour(c));
        EXPECT_FALSE(hal::is_reserved_colour(f));
        EXPECT_EQ(hal::object_class_by_colour(c), nullptr);
        EXPECT_EQ(hal::object_class_by_colour(f), nullptr);
      }
  hal::Image img;
  InstanceImage ids;
  for (const auto& info : CameraSim::standard_rig(0.0)) {
    cam.render({2, 3, 1.5, 0.3}, info, img, &ids);
    for (int v = 0; v < img.height; ++v)
      for (int u = 0; u < img.width; ++u) {
        const uint16_t id = ids.at(u, v);
        if (id != 0 && id < kDoorIdBase) {
          ASSERT_FALSE(hal::is_reserved_colour(px(img, u, v))) << u << "," << v;
        }
        if (id == 0) ASSERT_FALSE(hal::is_reserved_colour(px(img, u, v))) << u << "," << v;
      }
  }
}

// The door of two_rooms is 3 m ahead (x = 5, y 2.5..3.5); its handle, 0.15 m
// from the latch (y = 3.35) at 1 m, appears left of the centre column.
TEST(CameraSim, ClosedDoorWithHandleThenOpenDoorWithFrameAndTheRoomBehind) {
  World w(test::two_rooms(DoorState::Closed));
  CameraSim cam(w);
  hal::Image img;
  InstanceImage ids;
  cam.render({2, 3, 1.0, 0}, front(), img, &ids);
  EXPECT_EQ(px(img, 170, 119), hal::kClosedDoorColour);
  EXPECT_EQ(ids.at(170, 119), kDoorIdBase + 0);
  EXPECT_EQ(px(img, 141, 119), hal::kDoorHandleColour);
  EXPECT_FALSE(hal::is_reserved_colour(px(img, 160, 45)));  // lintel of a closed door
  ASSERT_TRUE(w.open_door("mid_door", 1, 1));
  w.run_for(std::chrono::seconds(2));
  cam.render({2, 3, 1.0, 0}, front(), img, &ids);
  EXPECT_EQ(px(img, 160, 45), hal::kOpenDoorColour);          // lintel of an open door
  EXPECT_LT(ids.at(170, 119), kDoorIdBase);                   // the far wall of the east room
  EXPECT_GE(ids.at(170, 119), kWallIdBase);
  EXPECT_FALSE(hal::is_reserved_colour(px(img, 170, 119)));
  EXPECT_NE(px(img, 141, 119), hal::kDoorHandleColour);
  // The east room's wall has the east room's tint, not the west room's.
  const hal::Rgb far = px(img, 170, 119);
  hal::Image west;
  cam.render({4, 3, 1.0, M_PI}, front(), west, nullptr);
  EXPECT_NE(far, px(west, 160, 119));
}

TEST(CameraSim, LabelsAreWrittenOnLargeObjects) {
  Scenario s = test::box_room();
  s.objects.push_back(test::make_object("sofa_1", "sofa", {5, 3}, {1.5, 1}, 0.9));
  World w(s);
  CameraSim cam(w);
  hal::Image img;
  InstanceImage ids;
  cam.render({2, 3, 1.0, 0}, front(), img, &ids);
  const hal::Rgb sofa = hal::find_object_class("sofa")->colour;
  int obj = 0, ink = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) {
      if (ids.at(u, v) != kObjectIdBase) continue;
      ++obj;
      const hal::Rgb c = px(img, u, v);
      if (c == hal::Rgb{255, 255, 255} || c == hal::Rgb{0, 0, 0}) ++ink;
      else EXPECT_EQ(c, sofa);
    }
  EXPECT_GT(obj, 1000);
  EXPECT_GT(ink, 20);
  EXPECT_LT(ink, obj / 5);  // the class colour still dominates
}

TEST(TopdownRenderer, DrawsTheGroundTruth) {
  World w(test::two_rooms(DoorState::Closed));
  TopdownRenderer r(w);
  hal::Image img = r.render();
  EXPECT_EQ(img.width, 10 * 40 + 48);
  EXPECT_EQ(img.height, 6 * 40 + 48);
  // The closed door is brown in the middle of the doorway.
  const hal::Vec2 d = r.to_pixel({5, 3.1});
  EXPECT_EQ(px(img, static_cast<int>(d.x), static_cast<int>(d.y)), hal::kClosedDoorColour);
  const hal::Vec2 wall = r.to_pixel({5, 1.0});
  EXPECT_EQ(px(img, static_cast<int>(wall.x), static_cast<int>(wall.y)), (hal::Rgb{0, 0, 0}));
  r.overlay_tracks(img, {{0, {{1, 1}, {2, 2}, {3, 1}}}});
  const hal::Vec2 t = r.to_pixel({1.5, 1.5});
  EXPECT_EQ(px(img, static_cast<int>(t.x), static_cast<int>(t.y)), robot_colour(0));
}

namespace dvlc::sim {
namespace {
// The static layer is cached between frames; a door that moves redraws it.
TEST(TopdownRenderer, CachedLayerFollowsTheDoors) {
  World w(test::two_rooms(DoorState::Closed));
  TopdownRenderer r(w);
  const hal::Image closed = r.render_bodies();
  EXPECT_EQ(r.render_bodies().rgb, closed.rgb);  // from the cache, unchanged
  ASSERT_TRUE(w.open_door("mid_door", 0));
  w.run_for(std::chrono::seconds(10));
  const hal::Image open = r.render_bodies();
  EXPECT_NE(open.rgb, closed.rgb);
  EXPECT_EQ(open.rgb, TopdownRenderer(w).render_bodies().rgb);  // as a fresh renderer draws it
  const hal::Vec2 d = r.to_pixel({5, 3.1});
  EXPECT_NE(px(open, static_cast<int>(d.x), static_cast<int>(d.y)), hal::kClosedDoorColour);
}
}  // namespace
}  // namespace dvlc::sim
