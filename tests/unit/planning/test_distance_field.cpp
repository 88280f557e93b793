// DistanceField against brute force, value for value (==, not near): the
// transform's squared distances are exact integers, so any exact method gives
// the same doubles. Random maps with thin walls, thick blobs (occupied cells
// with no free neighbour), empty and full windows, and windows clipped by the
// map's edge.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "onboard/planning/distance_field.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

GridMap random_map(std::mt19937& rng, int w, int h, double p_occ, int blobs) {
  GridSpec spec;
  spec.resolution = 0.1;
  spec.width = w;
  spec.height = h;
  GridMap m(spec);
  std::uniform_real_distribution<double> u(0, 1);
  std::uniform_int_distribution<int> ux(0, w - 1), uy(0, h - 1), ur(1, 6);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) m.set({x, y}, u(rng) < 0.2 ? Cell::Unknown : Cell::Free);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (u(rng) < p_occ) m.set({x, y}, Cell::Occupied);
  for (int b = 0; b < blobs; ++b) {
    const int cx = ux(rng), cy = uy(rng), r = ur(rng);
    for (int y = cy - r; y <= cy + r; ++y)
      for (int x = cx - r; x <= cx + r; ++x)
        if (m.in_bounds({x, y})) m.set({x, y}, Cell::Occupied);
  }
  return m;
}

// The signed distance of field cell (x, y) by brute force over the window.
double brute(const GridMap& m, CellIndex lo, int w, int h, int x, int y, bool unknown_is_occupied) {
  const auto obstacle = [&](int cx, int cy) {
    const Cell c = m.at({cx, cy});
    return c == Cell::Occupied || (unknown_is_occupied && c == Cell::Unknown);
  };
  const bool inside = obstacle(x, y);
  bool any_obstacle = false;
  long best = -1;
  for (int yy = lo.y; yy < lo.y + h; ++yy)
    for (int xx = lo.x; xx < lo.x + w; ++xx) {
      any_obstacle = any_obstacle || obstacle(xx, yy);
      if (obstacle(xx, yy) == inside) continue;
      const long d2 = long(xx - x) * (xx - x) + long(yy - y) * (yy - y);
      if (best < 0 || d2 < best) best = d2;
    }
  if (!any_obstacle) return DistanceField::kFar;
  if (best < 0) return inside ? -DistanceField::kFar : DistanceField::kFar;
  const double d = std::sqrt(double(best)) * m.resolution();
  return inside ? -d : d;
}

void expect_window(const GridMap& m, CellIndex lo, int w, int h, bool unknown_is_occupied) {
  DistanceField df;
  df.build_window(m, lo, w, h, unknown_is_occupied);
  const CellIndex o = df.origin();
  for (int fy = 0; fy < df.height(); ++fy)
    for (int fx = 0; fx < df.width(); ++fx)
      ASSERT_EQ(df.at_local(fx, fy), brute(m, o, df.width(), df.height(), o.x + fx, o.y + fy, unknown_is_occupied))
          << "window " << lo.x << "," << lo.y << " " << w << "x" << h << " cell " << fx << "," << fy;
}

}  // namespace

TEST(DistanceFieldExact, RandomMapsAndWindowsMatchBruteForce) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const int w = 12 + trial % 17, h = 9 + (trial * 5) % 19;
    const GridMap m = random_map(rng, w, h, trial % 4 == 0 ? 0.0 : 0.04 * (trial % 5), trial % 3);
    expect_window(m, {0, 0}, w, h, false);
    expect_window(m, {0, 0}, w, h, true);
    expect_window(m, {-3, 2}, w / 2 + 4, h, false);       // clipped by the map's edge
    expect_window(m, {w / 3, h / 4}, w / 2, h / 2, false);  // inner window
  }
}

namespace {
// An n x n map, occupied in columns x < occupied_cols, free beyond.
GridMap occupied_left(int n, int occupied_cols) {
  GridSpec spec;
  spec.resolution = 0.1;
  spec.width = spec.height = n;
  GridMap m(spec);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) m.set({x, y}, x < occupied_cols ? Cell::Occupied : Cell::Free);
  return m;
}
}  // namespace

TEST(DistanceFieldExact, AllOccupiedWindowIsMinusFar) {
  GridMap m = occupied_left(8, 8);
  expect_window(m, {0, 0}, 8, 8, false);
  m.set({0, 0}, Cell::Free);  // one free corner: every cell's depth counts from it
  expect_window(m, {0, 0}, 8, 8, false);
}

TEST(DistanceFieldExact, ManyDeepCellsMatchBruteForce) {
  GridMap m = occupied_left(30, 26);
  m.set({3, 20}, Cell::Free);
  expect_window(m, {0, 0}, 30, 30, false);
  expect_window(m, {0, 0}, 24, 30, false);  // no free cell in the window
}

TEST(SquaredDistanceTransform, MatchesBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int trial = 0; trial < 30; ++trial) {
    const int w = 1 + trial % 13, h = 1 + (trial * 7) % 11;
    std::vector<uint8_t> f(static_cast<size_t>(w) * h);
    for (auto& v : f) v = u(rng) < 0.1 * (trial % 4) ? 1 : 0;
    const auto g = squared_distance_transform(f, w, h);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        double best = 1e20;
        for (int yy = 0; yy < h; ++yy)
          for (int xx = 0; xx < w; ++xx)
            if (f[static_cast<size_t>(yy) * w + xx]) best = std::min(best, double((xx - x) * (xx - x) + (yy - y) * (yy - y)));
        ASSERT_EQ(g[static_cast<size_t>(y) * w + x], best) << trial << ": " << x << "," << y;
      }
  }
}
