#include <gtest/gtest.h>

#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/mapping/minimap_renderer.hpp"
#include "tests/unit/mapping/synthetic_maps.hpp"

namespace dvlc::onboard {
namespace {

using testing::fill_world;

hal::Rgb pixel(const hal::Image& img, int u, int v) {
  const uint8_t* p = img.at(u, v);
  return {p[0], p[1], p[2]};
}
hal::Rgb at_world(const hal::Image& img, const GridSpec& g, hal::Vec2 w) {
  int u, v;
  MinimapRenderer::world_to_pixel(g, w, u, v);
  return pixel(img, u, v);
}

class Minimap : public ::testing::Test {
 protected:
  void SetUp() override {
    map = testing::make_grid(24, 16);
    fill_world(map, 1, 1, 10, 10, Cell::Free);
    fill_world(map, 10, 1, 10.3, 10, Cell::Occupied);
    in.map = &map;
    in.self = {5, 5};
    in.self_target = {8, 8};
    in.candidates = {{7, {3, 8}}, {12, {6, 2}}};
    in.teammates = {{1, {2, 3}, hal::Vec2{20, 12}}};
    img = MinimapRenderer().render(in);
  }
  GridMap map;
  MinimapInput in;
  hal::Image img;
};

TEST_F(Minimap, FixedSizeAndOrientation) {
  EXPECT_EQ(img.width, minimap::kWidth);
  EXPECT_EQ(img.height, minimap::kHeight);
  EXPECT_EQ(img.rgb.size(), 640u * 480u * 3u);
  int u0, v0, u1, v1;
  MinimapRenderer::world_to_pixel(map.spec(), {5, 5}, u0, v0);
  MinimapRenderer::world_to_pixel(map.spec(), {5, 9}, u1, v1);
  EXPECT_LT(v1, v0);  // world +y is image up
  EXPECT_EQ(u0, u1);
  const hal::Vec2 back = MinimapRenderer::pixel_to_world(map.spec(), u0, v0);
  EXPECT_NEAR(back.x, 5, 0.3);
  EXPECT_NEAR(back.y, 5, 0.3);
  // The whole 24 x 16 m extent is visible.
  MinimapRenderer::world_to_pixel(map.spec(), {0.01, 0.01}, u0, v0);
  MinimapRenderer::world_to_pixel(map.spec(), {23.99, 15.99}, u1, v1);
  EXPECT_GE(u0, 0);
  EXPECT_GE(v1, 0);
  EXPECT_LT(u1, 640);
  EXPECT_LT(v0, 480);
}

TEST_F(Minimap, LegendColoursAtKnownPlaces) {
  const GridSpec& g = map.spec();
  EXPECT_EQ(at_world(img, g, in.self), minimap::kSelf);
  EXPECT_EQ(at_world(img, g, {10.15, 6}), minimap::kWall);
  EXPECT_EQ(at_world(img, g, {16, 4}), minimap::kUnknown);
  EXPECT_EQ(at_world(img, g, {7, 4}), minimap::kExplored);
  EXPECT_EQ(at_world(img, g, in.teammates[0].position), minimap::kTeammate);
  int u, v;
  MinimapRenderer::world_to_pixel(g, *in.self_target, u, v);
  EXPECT_EQ(pixel(img, u + 7, v), minimap::kSelfTarget);
  EXPECT_EQ(pixel(img, u, v), minimap::kExplored);  // a ring, not a disc
  MinimapRenderer::world_to_pixel(g, *in.teammates[0].target, u, v);
  EXPECT_EQ(pixel(img, u, v - 7), minimap::kTeammateTarget);
  // Cross arms ~9 px across.
  MinimapRenderer::world_to_pixel(g, in.self, u, v);
  EXPECT_EQ(pixel(img, u + 4, v), minimap::kSelf);
  EXPECT_EQ(pixel(img, u, v - 4), minimap::kSelf);
  EXPECT_NE(pixel(img, u + 6, v), minimap::kSelf);
}

TEST_F(Minimap, CandidateSquareCarriesItsId) {
  const GridSpec& g = map.spec();
  for (const MinimapCandidate& c : in.candidates) {
    int u, v;
    MinimapRenderer::world_to_pixel(g, c.position, u, v);
    for (int dv = -2; dv <= 2; ++dv)
      for (int du = -2; du <= 2; ++du) {
        const hal::Rgb p = pixel(img, u + du, v + dv);
        ASSERT_TRUE(minimap::is_candidate_pixel(p));
        EXPECT_EQ(p, minimap::candidate_colour(c.id));
      }
    // The square is ~15 px; its number is printed in black right beside it.
    EXPECT_EQ(pixel(img, u + minimap::kCandidateHalfSize, v), minimap::candidate_colour(c.id));
    int black = 0, black_left = 0;
    for (int dv = -6; dv <= 6; ++dv) {
      for (int du = minimap::kCandidateHalfSize + 1; du <= minimap::kCandidateHalfSize + 20; ++du)
        black += pixel(img, u + du, v + dv) == minimap::kWall;
      for (int du = -minimap::kCandidateHalfSize - 20; du < -minimap::kCandidateHalfSize; ++du)
        black_left += pixel(img, u + du, v + dv) == minimap::kWall;
    }
    EXPECT_GE(black, c.id >= 10 ? 20 : 8) << c.id;
    EXPECT_EQ(black_left, 0);
  }
  // '7' has a full top bar three font pixels wide (6 px at scale 2).
  int u, v;
  MinimapRenderer::world_to_pixel(g, in.candidates[0].position, u, v);
  const int tu = u + minimap::kCandidateHalfSize + 3, tv = v - 5;
  for (int du = 0; du < 6; ++du) EXPECT_EQ(pixel(img, tu + du, tv), minimap::kWall) << du;
  EXPECT_EQ(pixel(img, tu, tv + 4), minimap::kUnknown);  // the white tag under the digit
}

TEST_F(Minimap, EveryCandidatePixelIsACandidate) {
  // No other layer may use the candidate colours.
  int n = 0;
  for (int v = 0; v < img.height; ++v)
    for (int u = 0; u < img.width; ++u) n += minimap::is_candidate_pixel(pixel(img, u, v));
  EXPECT_EQ(n, 2 * 15 * 15);
}

TEST(MinimapRendererNoMap, BlankIsUnknown) {
  const hal::Image img = MinimapRenderer().render(MinimapInput{});
  ASSERT_EQ(img.width, 640);
  EXPECT_EQ(pixel(img, 320, 240), minimap::kUnknown);
}

}  // namespace
}  // namespace dvlc::onboard
