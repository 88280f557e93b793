#include <gtest/gtest.h>

#include <chrono>
#include <queue>
#include <random>
#include <cmath>

#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/perception/image_analysis.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
namespace mm = dvlc::onboard::minimap;

namespace {

hal::Image make_image(int w, int h, hal::Rgb fill) {
  hal::Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    img.rgb[i] = fill.r;
    img.rgb[i + 1] = fill.g;
    img.rgb[i + 2] = fill.b;
  }
  return img;
}

void put(hal::Image& img, int u, int v, hal::Rgb c) {
  if (u < 0 || v < 0 || u >= img.width || v >= img.height) return;
  uint8_t* p = img.at(u, v);
  p[0] = c.r;
  p[1] = c.g;
  p[2] = c.b;
}

void fill_rect(hal::Image& img, int u0, int v0, int u1, int v1, hal::Rgb c) {  // half-open
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) put(img, u, v, c);
}

// Candidate square of side 2*half+1 centred on (u, v) with its "digits"
// (black strokes) drawn over it.
void draw_candidate(hal::Image& img, int id, int u, int v) {
  const int h = mm::kCandidateHalfSize;
  fill_rect(img, u - h, v - h, u + h + 1, v + h + 1, mm::candidate_colour(id));
  fill_rect(img, u - 4, v - 3, u - 3, v + 4, {0, 0, 0});
  fill_rect(img, u + 1, v - 3, u + 4, v - 2, {0, 0, 0});
  fill_rect(img, u + 3, v - 3, u + 4, v + 4, {0, 0, 0});
  fill_rect(img, u - 5, v, u + 6, v + 1, {255, 255, 255});  // a stroke right across
}

void draw_cross(hal::Image& img, int u, int v, hal::Rgb c) {
  for (int d = -6; d <= 6; ++d) {
    put(img, u + d, v + d, c);
    put(img, u + d + 1, v + d, c);
    put(img, u + d, v - d, c);
    put(img, u + d + 1, v - d, c);
  }
}

void draw_circle(hal::Image& img, int u, int v, int r, hal::Rgb c) {
  for (int dv = -r - 1; dv <= r + 1; ++dv)
    for (int du = -r - 1; du <= r + 1; ++du) {
      const double d = std::hypot(du, dv);
      if (d >= r - 1.0 && d <= r + 0.5) put(img, u + du, v + dv, c);
    }
}

// A synthetic mini-map: unknown white, an explored pink area with black walls.
hal::Image synthetic_minimap() {
  hal::Image img = make_image(mm::kWidth, mm::kHeight, mm::kUnknown);
  fill_rect(img, 40, 40, 600, 440, mm::kExplored);
  fill_rect(img, 38, 38, 602, 40, mm::kWall);
  fill_rect(img, 38, 440, 602, 442, mm::kWall);
  fill_rect(img, 320, 40, 322, 300, mm::kWall);
  draw_candidate(img, 3, 100, 120);
  draw_candidate(img, 17, 500, 400);
  draw_cross(img, 200, 200, mm::kSelf);
  draw_cross(img, 400, 100, mm::kTeammate);
  draw_cross(img, 450, 350, mm::kTeammate);
  draw_circle(img, 520, 80, 8, mm::kTeammateTarget);
  draw_circle(img, 150, 380, 8, mm::kTeammateTarget);
  draw_circle(img, 100, 120, 12, mm::kSelfTarget);  // own target around candidate 3
  return img;
}

}  // namespace

TEST(MinimapReader, ReadsTheLegendBack) {
  const auto r = read_minimap(synthetic_minimap());
  ASSERT_EQ(r.candidates.size(), 2u);
  EXPECT_EQ(r.candidates[0].id, 3);
  EXPECT_EQ(r.candidates[0].u, 100);
  EXPECT_EQ(r.candidates[0].v, 120);
  EXPECT_EQ(r.candidates[1].id, 17);
  EXPECT_EQ(r.candidates[1].u, 500);
  EXPECT_EQ(r.candidates[1].v, 400);

  ASSERT_TRUE(r.self.has_value());
  EXPECT_EQ(r.self->id, -1);
  EXPECT_NEAR(r.self->u, 200, 1);
  EXPECT_NEAR(r.self->v, 200, 1);

  ASSERT_EQ(r.teammates.size(), 2u);
  EXPECT_NEAR(r.teammates[0].u, 400, 1);
  EXPECT_NEAR(r.teammates[0].v, 100, 1);
  EXPECT_NEAR(r.teammates[1].u, 450, 1);
  EXPECT_NEAR(r.teammates[1].v, 350, 1);

  ASSERT_EQ(r.teammate_targets.size(), 2u);
  EXPECT_NEAR(r.teammate_targets[0].u, 520, 1);
  EXPECT_NEAR(r.teammate_targets[0].v, 80, 1);
  EXPECT_NEAR(r.teammate_targets[1].u, 150, 1);
  EXPECT_NEAR(r.teammate_targets[1].v, 380, 1);

  ASSERT_TRUE(r.self_target.has_value());
  EXPECT_NEAR(r.self_target->u, 100, 1);
  EXPECT_NEAR(r.self_target->v, 120, 1);
}

TEST(MinimapReader, EmptyAndBlankMaps) {
  const auto e = read_minimap(hal::Image{});
  EXPECT_TRUE(e.candidates.empty());
  const auto b = read_minimap(make_image(mm::kWidth, mm::kHeight, mm::kUnknown));
  EXPECT_TRUE(b.candidates.empty());
  EXPECT_FALSE(b.self.has_value());
  EXPECT_FALSE(b.self_target.has_value());
  EXPECT_TRUE(b.teammates.empty());
}

TEST(PixelDistances, OpenSpaceIsOctile) {
  const hal::Image img = make_image(100, 100, mm::kExplored);
  const auto d = pixel_distances(img, 10, 10);
  ASSERT_EQ(d.size(), 100u * 100u);
  EXPECT_FLOAT_EQ(d[10 * 100 + 10], 0.0f);
  EXPECT_NEAR(d[10 * 100 + 20], 10.0, 1e-4);
  EXPECT_NEAR(d[20 * 100 + 20], 10.0 * std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(d[40 * 100 + 20], 30.0 + 10.0 * (std::sqrt(2.0) - 1.0), 1e-4);
}

TEST(PixelDistances, AroundAWall) {
  hal::Image img = make_image(100, 100, mm::kExplored);
  fill_rect(img, 50, 0, 51, 81, mm::kWall);  // column 50, rows 0..80
  const auto d = pixel_distances(img, 40, 40);
  // Via (50, 81): octile (10, 41) twice.
  const double expected = 2.0 * (41.0 + 10.0 * (std::sqrt(2.0) - 1.0));
  EXPECT_NEAR(d[40 * 100 + 60], expected, 1e-3);
  EXPECT_FLOAT_EQ(d[40 * 100 + 50], -1.0f);  // the wall itself
}

TEST(PixelDistances, UnreachableAndDiagonalWalls) {
  hal::Image img = make_image(60, 60, mm::kExplored);
  // A closed one-pixel diagonal wall: an 8-connected diamond around (30,30).
  for (int k = 0; k <= 10; ++k) {
    put(img, 30 + k, 20 + k, mm::kWall);
    put(img, 40 - k, 30 + k, mm::kWall);
    put(img, 30 - k, 40 - k, mm::kWall);
    put(img, 20 + k, 30 - k, mm::kWall);
  }
  fill_rect(img, 0, 55, 60, 60, mm::kUnknown);  // unknown is not passable
  const auto d = pixel_distances(img, 5, 5);
  EXPECT_GT(d[5 * 60 + 50], 0.0f);
  EXPECT_FLOAT_EQ(d[30 * 60 + 30], -1.0f);  // inside the diamond
  EXPECT_FLOAT_EQ(d[57 * 60 + 10], -1.0f);  // unknown
  // Markers are passable.
  put(img, 5, 54, mm::kSelf);
  EXPECT_FLOAT_EQ(pixel_distances(img, 5, 5)[54 * 60 + 5], 49.0f);
  // Start outside the image.
  const auto out = pixel_distances(img, -1, 5);
  for (float x : out) ASSERT_FLOAT_EQ(x, -1.0f);
}

TEST(PixelDistances, FullMinimapIsFast) {
  const hal::Image img = synthetic_minimap();
  const auto t0 = std::chrono::steady_clock::now();
  constexpr int kRuns = 10;
  std::vector<float> d;
  for (int i = 0; i < kRuns; ++i) d = pixel_distances(img, 200, 200);
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / kRuns;
  std::printf("pixel_distances 640x480: %.2f ms per call\n", ms);
  // From self to candidate 17 around the inner wall.
  EXPECT_FLOAT_EQ(d[400 * mm::kWidth + 500], -1.0f);  // a digit stroke over the centre
  const float to17 = pixel_distance_near(d, mm::kWidth, mm::kHeight, 500, 400);
  // Around the inner wall's end (321, 300): at least the two straight legs.
  EXPECT_GT(to17, std::hypot(321 - 200, 300 - 200) + std::hypot(500 - 321, 400 - 300) - 10);
  EXPECT_LT(to17, 400.0f);
  EXPECT_FLOAT_EQ(d[10 * mm::kWidth + 10], -1.0f);  // unknown corner
  const auto t1 = std::chrono::steady_clock::now();
  for (int i = 0; i < kRuns; ++i) (void)read_minimap(img);
  std::printf("read_minimap 640x480: %.2f ms per call\n",
              std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count() / kRuns);
}

namespace {

// Plain Dijkstra with a binary heap, same rules, for comparison.
std::vector<float> reference_distances(const hal::Image& img, int u0, int v0) {
  const int w = img.width, h = img.height;
  std::vector<uint8_t> pass(static_cast<size_t>(w) * h);
  for (int v = 0; v < h; ++v)
    for (int u = 0; u < w; ++u) {
      const uint8_t* p = img.at(u, v);
      pass[v * w + u] = hal::Rgb{p[0], p[1], p[2]} == mm::kExplored;
    }
  pass[v0 * w + u0] = 1;
  std::vector<double> d(pass.size(), INFINITY);
  using Q = std::pair<double, int>;
  std::priority_queue<Q, std::vector<Q>, std::greater<>> q;
  d[v0 * w + u0] = 0;
  q.push({0, v0 * w + u0});
  while (!q.empty()) {
    auto [dd, p] = q.top();
    q.pop();
    if (dd > d[p]) continue;
    const int u = p % w, v = p / w;
    for (int dv = -1; dv <= 1; ++dv)
      for (int du = -1; du <= 1; ++du) {
        if (!du && !dv) continue;
        const int uu = u + du, vv = v + dv;
        if (uu < 0 || vv < 0 || uu >= w || vv >= h || !pass[vv * w + uu]) continue;
        if (du && dv && !pass[v * w + uu] && !pass[vv * w + u]) continue;
        const double nd = dd + (du && dv ? std::sqrt(2.0) : 1.0);
        if (nd < d[vv * w + uu]) {
          d[vv * w + uu] = nd;
          q.push({nd, vv * w + uu});
        }
      }
  }
  std::vector<float> out(d.size());
  for (size_t i = 0; i < d.size(); ++i) out[i] = std::isfinite(d[i]) ? static_cast<float>(d[i]) : -1.0f;
  return out;
}

}  // namespace

TEST(PixelDistances, MatchesPlainDijkstraOnRandomMazes) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int w = 5 + static_cast<int>(rng() % 60), h = 5 + static_cast<int>(rng() % 40);
    hal::Image img = make_image(w, h, mm::kExplored);
    const int walls = static_cast<int>(rng() % (w * h / 2 + 1));
    for (int k = 0; k < walls; ++k) put(img, static_cast<int>(rng() % w), static_cast<int>(rng() % h), mm::kWall);
    const int u0 = static_cast<int>(rng() % w), v0 = static_cast<int>(rng() % h);
    const auto got = pixel_distances(img, u0, v0);
    const auto want = reference_distances(img, u0, v0);
    ASSERT_EQ(got.size(), want.size());
    for (size_t i = 0; i < got.size(); ++i) ASSERT_NEAR(got[i], want[i], 1e-3) << "trial " << trial << " pixel " << i;
  }
}
