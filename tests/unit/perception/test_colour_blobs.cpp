#include <gtest/gtest.h>

#include "onboard/perception/image_analysis.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

hal::Image make_image(int w, int h, hal::Rgb fill) {
  hal::Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      uint8_t* p = img.at(u, v);
      p[0] = fill.r;
      p[1] = fill.g;
      p[2] = fill.b;
    }
  return img;
}

void fill_rect(hal::Image& img, int u0, int v0, int u1, int v1, hal::Rgb c) {  // half-open
  for (int v = std::max(0, v0); v < std::min(img.height, v1); ++v)
    for (int u = std::max(0, u0); u < std::min(img.width, u1); ++u) {
      uint8_t* p = img.at(u, v);
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
    }
}

// Crude "text": 5x7 glyph cells with strokes, one blank column between
// glyphs, plus an underline that crosses the whole word.
void draw_text(hal::Image& img, int u0, int v0, int glyphs, hal::Rgb c) {
  for (int g = 0; g < glyphs; ++g) {
    const int gu = u0 + g * 6;
    fill_rect(img, gu, v0, gu + 1, v0 + 7, c);          // left stroke
    fill_rect(img, gu + 4, v0, gu + 5, v0 + 7, c);      // right stroke
    fill_rect(img, gu, v0 + 3, gu + 5, v0 + 4, c);      // bar
    if (g % 2) fill_rect(img, gu, v0, gu + 5, v0 + 1, c);  // top on every other glyph
  }
  fill_rect(img, u0 - 3, v0 + 8, u0 + glyphs * 6 + 3, v0 + 10, c);  // underline, 2 px
}

const hal::Rgb kWallGrey{128, 128, 128};
const hal::Rgb kFloorGrey{90, 88, 85};

}  // namespace

TEST(ColourBlobs, TwoObjectsWithLabelTextGiveTwoBlobs) {
  hal::Image img = make_image(320, 240, kWallGrey);
  fill_rect(img, 0, 160, 320, 240, kFloorGrey);
  const auto* clock = hal::find_object_class("clock");
  const auto* sofa = hal::find_object_class("sofa");
  ASSERT_TRUE(clock && sofa);
  fill_rect(img, 40, 30, 70, 60, clock->colour);
  fill_rect(img, 150, 120, 270, 190, sofa->colour);
  // White label text right across the sofa, wider than it, so its strokes
  // and underline cut the sofa's pixels apart; black text on the clock.
  draw_text(img, 140, 150, 23, {255, 255, 255});
  draw_text(img, 44, 40, 3, {0, 0, 0});

  const auto blobs = find_colour_blobs(img);
  ASSERT_EQ(blobs.size(), 2u);
  // Largest first: the sofa.
  EXPECT_EQ(blobs[0].cls, sofa);
  EXPECT_EQ(blobs[0].name, "sofa");
  EXPECT_EQ(blobs[0].box.x_min, 150);
  EXPECT_EQ(blobs[0].box.y_min, 120);
  EXPECT_EQ(blobs[0].box.x_max, 270);
  EXPECT_EQ(blobs[0].box.y_max, 190);
  EXPECT_EQ(blobs[1].cls, clock);
  EXPECT_EQ(blobs[1].box.x_min, 40);
  EXPECT_EQ(blobs[1].box.y_min, 30);
  EXPECT_EQ(blobs[1].box.x_max, 70);
  EXPECT_EQ(blobs[1].box.y_max, 60);
  EXPECT_EQ(blobs[1].box.width(), 30);
}

TEST(ColourBlobs, ShadedPixelsWithinToleranceStillMatch) {
  hal::Image img = make_image(100, 100, kWallGrey);
  const auto* tv = hal::find_object_class("tv");
  for (int v = 20; v < 50; ++v)
    for (int u = 20; u < 60; ++u) {
      uint8_t* p = img.at(u, v);
      p[0] = static_cast<uint8_t>((u + v) % 7);
      p[1] = static_cast<uint8_t>((u * 3) % 5);
      p[2] = static_cast<uint8_t>(255 - (v % 9));
    }
  const auto blobs = find_colour_blobs(img);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].cls, tv);
  EXPECT_EQ(blobs[0].pixels, 30 * 40);
}

TEST(ColourBlobs, GreyWallsAndFloorGiveNone) {
  hal::Image img = make_image(320, 240, kWallGrey);
  fill_rect(img, 0, 150, 320, 240, kFloorGrey);
  fill_rect(img, 100, 0, 140, 150, {200, 180, 160});  // beige wall, low saturation
  fill_rect(img, 200, 0, 210, 150, {60, 60, 70});     // dark edge
  for (int u = 0; u < 320; ++u) fill_rect(img, u, 100, u + 1, 110, {uint8_t(u % 256), uint8_t(u % 256), uint8_t(u % 256)});
  draw_text(img, 20, 20, 5, {255, 255, 255});
  EXPECT_TRUE(find_colour_blobs(img).empty());
  EXPECT_FALSE(find_closed_door(img).has_value());
}

TEST(ColourBlobs, SmallSpecksAreDropped) {
  hal::Image img = make_image(64, 64, kWallGrey);
  fill_rect(img, 10, 10, 13, 13, {255, 0, 0});  // 9 px < 12
  EXPECT_TRUE(find_colour_blobs(img).empty());
  EXPECT_EQ(find_colour_blobs(img, 5).size(), 1u);
}

TEST(ColourBlobs, DoorColoursAreNamedBlobsWithoutClass) {
  hal::Image img = make_image(100, 100, kWallGrey);
  fill_rect(img, 10, 10, 30, 60, hal::kOpenDoorColour);
  const auto blobs = find_colour_blobs(img);
  ASSERT_EQ(blobs.size(), 1u);
  EXPECT_EQ(blobs[0].cls, nullptr);
  EXPECT_EQ(blobs[0].name, "open door");
}

TEST(ClosedDoor, PanelWithHandle) {
  hal::Image img = make_image(320, 240, kWallGrey);
  fill_rect(img, 0, 170, 320, 240, kFloorGrey);
  fill_rect(img, 120, 40, 170, 175, hal::kClosedDoorColour);  // 50 x 135
  fill_rect(img, 160, 105, 165, 110, hal::kDoorHandleColour);
  fill_rect(img, 10, 10, 310, 35, hal::kClosedDoorColour);    // larger, but wider than tall: not a doorway
  const auto door = find_closed_door(img);
  ASSERT_TRUE(door.has_value());
  EXPECT_EQ(door->panel.x_min, 120);
  EXPECT_EQ(door->panel.y_min, 40);
  EXPECT_EQ(door->panel.x_max, 170);
  EXPECT_EQ(door->panel.y_max, 175);
  EXPECT_EQ(door->pixels, 50 * 135 - 25);
  ASSERT_TRUE(door->handle.has_value());
  EXPECT_EQ(door->handle->x_min, 160);
  EXPECT_EQ(door->handle->y_min, 105);
  EXPECT_EQ(door->handle->x_max, 165);
  EXPECT_EQ(door->handle->y_max, 110);
}

TEST(ClosedDoor, PanelWithoutVisibleHandleAndTooSmallPanel) {
  hal::Image img = make_image(320, 240, kWallGrey);
  fill_rect(img, 20, 20, 60, 140, hal::kClosedDoorColour);
  fill_rect(img, 200, 100, 205, 105, hal::kDoorHandleColour);  // a handle elsewhere is not this door's
  auto door = find_closed_door(img);
  ASSERT_TRUE(door.has_value());
  EXPECT_FALSE(door->handle.has_value());

  hal::Image small = make_image(100, 100, kWallGrey);
  fill_rect(small, 20, 20, 28, 35, hal::kClosedDoorColour);  // 120 px < 150
  EXPECT_FALSE(find_closed_door(small).has_value());
  EXPECT_TRUE(find_closed_door(small, 100).has_value());
}

TEST(ColourBlobs, EmptyImage) {
  EXPECT_TRUE(find_colour_blobs(hal::Image{}).empty());
  EXPECT_FALSE(find_closed_door(hal::Image{}).has_value());
}

TEST(ColourBlobs, SameClassFarApartStaysTwoAndOtherColoursAreNotBridged) {
  hal::Image img = make_image(200, 100, kWallGrey);
  const hal::Rgb red{255, 0, 0};
  fill_rect(img, 10, 10, 40, 40, red);
  fill_rect(img, 40 + kBlobMaxGap + 1, 10, 80, 40, red);  // one pixel more than a bridgeable gap
  EXPECT_EQ(find_colour_blobs(img).size(), 2u);
  fill_rect(img, 40, 10, 40 + kBlobMaxGap + 1, 40, {255, 255, 255});
  fill_rect(img, 40, 20, 41, 21, red);  // a speck in the gap: now everything is within reach
  EXPECT_EQ(find_colour_blobs(img).size(), 1u);

  hal::Image two = make_image(200, 100, kWallGrey);
  fill_rect(two, 10, 10, 40, 40, red);
  fill_rect(two, 42, 10, 80, 40, red);
  fill_rect(two, 40, 10, 42, 40, {0, 0, 255});  // a tv-blue strip between: not a gap
  const auto blobs = find_colour_blobs(two, 1);
  ASSERT_EQ(blobs.size(), 3u);
  EXPECT_EQ(blobs[0].name, "clock");
  EXPECT_EQ(blobs[0].box.x_min, 42);
  EXPECT_EQ(blobs[1].name, "clock");
  EXPECT_EQ(blobs[2].name, "tv");
}
