// A* on small grids: optimal against an independent Dijkstra and against
// hand-computed octile lengths; inflation; goal snapping; no path.
#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <string>

#include "onboard/planning/astar.hpp"
#include "onboard/planning/distance_field.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

const double kSqrt2 = std::sqrt(2.0);

// '#' occupied, '.' free, '?' unknown; the first string is the top row.
GridMap make_map(const std::vector<std::string>& rows, double res = 1.0) {
  GridSpec spec;
  spec.resolution = res;
  spec.height = static_cast<int>(rows.size());
  spec.width = static_cast<int>(rows[0].size());
  GridMap m(spec);
  for (int r = 0; r < spec.height; ++r)
    for (int x = 0; x < spec.width; ++x) {
      const char ch = rows[r][x];
      m.set({x, spec.height - 1 - r}, ch == '#' ? Cell::Occupied : ch == '?' ? Cell::Unknown : Cell::Free);
    }
  return m;
}

hal::Vec2 centre(const GridMap& m, int x, int y) { return m.to_world({x, y}); }

// Independent reference: brute-force inflation and Dijkstra with the same
// move rules (8-connected, no corner cutting, unknown multiplier).
double dijkstra(const GridMap& m, CellIndex s, CellIndex t, double radius, double unknown_cost) {
  const int w = m.width(), h = m.height();
  std::vector<int> blocked(w * h, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int yy = 0; yy < h; ++yy)
        for (int xx = 0; xx < w; ++xx)
          if (m.at({xx, yy}) == Cell::Occupied &&
              std::hypot(double(xx - x), double(yy - y)) * m.resolution() <= radius + 1e-12)
            blocked[y * w + x] = 1;
  std::vector<double> d(w * h, 1e300);
  using E = std::pair<double, int>;
  std::priority_queue<E, std::vector<E>, std::greater<E>> q;
  d[s.y * w + s.x] = 0;
  q.push({0, s.y * w + s.x});
  while (!q.empty()) {
    auto [dist, i] = q.top();
    q.pop();
    if (dist > d[i]) continue;
    const int x = i % w, y = i / w;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h || blocked[ny * w + nx]) continue;
        if (dx && dy && (blocked[y * w + nx] || blocked[ny * w + x])) continue;
        double c = (dx && dy ? kSqrt2 : 1.0) * m.resolution();
        if (m.at({nx, ny}) == Cell::Unknown) c *= unknown_cost;
        if (dist + c < d[ny * w + nx]) {
          d[ny * w + nx] = dist + c;
          q.push({dist + c, ny * w + nx});
        }
      }
  }
  return d[t.y * w + t.x];
}

AstarConfig zero_inflation() {
  AstarConfig c;
  c.inflation_radius = 0.0;
  return c;
}

}  // namespace

TEST(Astar, EmptyGridIsOctile) {
  const GridMap m = make_map(std::vector<std::string>(6, std::string(10, '.')));
  Astar a(zero_inflation());
  const auto p = a.plan(m, centre(m, 0, 0), centre(m, 9, 5));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->cost, 5 * kSqrt2 + 4, 1e-9);
  EXPECT_NEAR(p->length, 5 * kSqrt2 + 4, 1e-9);
  EXPECT_EQ(p->points.size(), 10u);
}

TEST(Astar, WallWithGapHandComputed) {
  // Wall at x = 4 with a one-cell gap at y = 5 (top rows first).
  const GridMap m = make_map({
      "..........",  // y=6
      "....#.....",  // y=5
      "..........",  // y=4: the gap
      "....#.....",  // y=3
      "....#.....",  // y=2
      "....#.....",  // y=1
      "....#.....",  // y=0
  });
  // From (0,0) to (9,0) through the gap at (4,4). No corner cutting at the
  // wall ends, so: (0,0)-(3,3) 3 diagonals, up to (3,4), right to (5,4),
  // then (5,4)-(9,0) 4 diagonals: 7*sqrt2 + 3.
  Astar a(zero_inflation());
  const auto p = a.plan(m, centre(m, 0, 0), centre(m, 9, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->cost, 7 * kSqrt2 + 3, 1e-9);
  EXPECT_NEAR(p->cost, dijkstra(m, {0, 0}, {9, 0}, 0.0, 2.0), 1e-9);
}

TEST(Astar, MazeMatchesDijkstra) {
  const GridMap m = make_map({
      "..#.......#.",
      "..#.####..#.",
      "..#....#..#.",
      "..####.#.##.",
      "......?#....",
      ".####.##.##.",
      ".#....#...#.",
      ".#.####.#.#.",
      "...#....#...",
  });
  for (double unknown_cost : {1.0, 2.0, 5.0}) {
    AstarConfig c = zero_inflation();
    c.unknown_cost = unknown_cost;
    Astar a(c);
    for (auto [s, t] : {std::pair<CellIndex, CellIndex>{{0, 0}, {11, 8}}, {{3, 6}, {9, 0}}, {{0, 8}, {11, 0}},
                        {{4, 0}, {3, 8}}}) {
      const double ref = dijkstra(m, s, t, 0.0, unknown_cost);
      const auto p = a.plan(m, centre(m, s.x, s.y), centre(m, t.x, t.y));
      ASSERT_LT(ref, 1e200);
      ASSERT_TRUE(p) << s.x << "," << s.y;
      EXPECT_NEAR(p->cost, ref, 1e-9);
    }
  }
}

TEST(Astar, InflatedMatchesDijkstraAndKeepsClearance) {
  std::vector<std::string> rows(30, std::string(40, '.'));
  for (int r = 0; r < 22; ++r) rows[r][12] = '#';
  for (int r = 8; r < 30; ++r) rows[r][26] = '#';
  const GridMap m = make_map(rows, 0.1);
  AstarConfig c;
  c.inflation_radius = 0.35;
  Astar a(c);
  const auto p = a.plan(m, centre(m, 2, 2), centre(m, 37, 27));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->cost, dijkstra(m, {2, 2}, {37, 27}, 0.35, 2.0), 1e-9);
  for (const auto& q : p->points)
    for (int y = 0; y < m.height(); ++y)
      for (int x = 0; x < m.width(); ++x)
        if (m.at({x, y}) == Cell::Occupied) {
          const auto o = m.to_world({x, y});
          EXPECT_GT(std::hypot(o.x - q.x, o.y - q.y), 0.35);
        }
}

TEST(Astar, NoPath) {
  const GridMap m = make_map({
      "....#....",
      "....#....",
      "....#....",
  });
  Astar a(zero_inflation());
  EXPECT_FALSE(a.plan(m, centre(m, 0, 0), centre(m, 8, 2)));
  AstarConfig closed = zero_inflation();
  closed.unknown_is_free = false;
  const GridMap u = make_map({"...?..."});
  EXPECT_FALSE(Astar(closed).plan(u, centre(u, 0, 0), centre(u, 6, 0)));
  EXPECT_TRUE(Astar(zero_inflation()).plan(u, centre(u, 0, 0), centre(u, 6, 0)));
}

TEST(Astar, UnknownCostMultiplier) {
  // A straight unknown corridor vs a free detour.
  const GridMap m = make_map({
      ".......",
      ".#####.",
      "???????",
  });
  AstarConfig c = zero_inflation();
  c.unknown_cost = 1.0;
  auto p = Astar(c).plan(m, centre(m, 0, 0), centre(m, 6, 0));
  ASSERT_TRUE(p);
  EXPECT_NEAR(p->cost, 6.0, 1e-9);
  c.unknown_cost = 3.0;
  p = Astar(c).plan(m, centre(m, 0, 0), centre(m, 6, 0));
  ASSERT_TRUE(p);
  // Detour over the top: 2 diag up, 2 straight, 2 diag down... with the wall
  // no corner cutting: up 2 at column 0, right 6, down 2 with unknown at ends.
  EXPECT_NEAR(p->cost, dijkstra(m, {0, 0}, {6, 0}, 0.0, 3.0), 1e-9);
  EXPECT_LT(p->cost, 18.0);
}

TEST(Astar, GoalSnappingWithinOneMetre) {
  std::vector<std::string> rows(20, std::string(20, '.'));
  for (int r = 0; r < 20; ++r) rows[r][10] = '#';
  rows[10][10] = '.';  // a gap at y = 9
  const GridMap m = make_map(rows, 0.1);
  AstarConfig c;
  c.inflation_radius = 0.25;
  Astar a(c);
  // Goal on the wall near x=10: snapped to the nearest free cell, 3 cells
  // away (inflation 0.25 blocks 2 cells either side); of the two equally near
  // cells, the one nearer the start.
  const hal::Vec2 goal = centre(m, 10, 2);
  const auto p = a.plan(m, centre(m, 2, 2), goal);
  ASSERT_TRUE(p);
  const auto end = p->points.back();
  EXPECT_NEAR(std::hypot(end.x - goal.x, end.y - goal.y), 0.3, 1e-9);
  EXPECT_LT(end.x, goal.x);  // the reachable side
  // Too far inside an obstacle region: nothing within 1 m.
  std::vector<std::string> big(40, std::string(40, '#'));
  for (int r = 30; r < 40; ++r) big[r] = std::string(40, '.');  // y = 0..9 free
  const GridMap b = make_map(big, 0.1);
  EXPECT_FALSE(a.plan(b, centre(b, 1, 0), centre(b, 20, 30)));
}

// Seen in a generated home (gen home_20): the garage just opened, unknown
// inside, a goal in it 0.4 m from its side wall. Unknown is blocked for the
// base, so the goal snapped to the nearest known floor: behind the wall, in
// the room next door, where the base drove round to and "arrived".
TEST(Astar, AGoalInOpenSpaceIsNotSnappedBehindAWall) {
  // Columns 0-19 a room unknown inside, column 20 its wall, 21-39 known floor.
  std::vector<std::string> rows(30, std::string(40, '.'));
  for (auto& r : rows) {
    for (int x = 0; x < 20; ++x) r[x] = '?';
    r[20] = '#';
  }
  const GridMap m = make_map(rows, 0.1);
  AstarConfig c;
  c.inflation_radius = 0.45;
  c.unknown_is_free = false;
  Astar a(c);
  const hal::Vec2 start = centre(m, 32, 15);
  EXPECT_FALSE(a.plan(m, start, centre(m, 16, 15))) << "the goal's side of the wall has no floor to stand on";
  // On the floor's side the same distance from the wall, it snaps as before.
  const auto p = a.plan(m, start, centre(m, 24, 15));
  ASSERT_TRUE(p);
  EXPECT_GT(p->points.back().x, centre(m, 20, 15).x);
  EXPECT_LE(std::hypot(p->points.back().x - centre(m, 24, 15).x, p->points.back().y - centre(m, 24, 15).y), 0.1 + 1e-9);
  // Behind a wall where the goal's side is known floor too, the path ends
  // on the goal's side (through a doorway at rows 0-4).
  std::vector<std::string> two(30, std::string(40, '.'));
  for (int r = 5; r < 30; ++r) two[r][20] = '#';
  const GridMap t = make_map(two, 0.1);
  const auto q = a.plan(t, start, centre(t, 18, 25));
  ASSERT_TRUE(q);
  EXPECT_LT(q->points.back().x, centre(t, 20, 25).x) << "ends on the goal's side of the wall";
}

TEST(Astar, UnreachableGoalNearAWallEndsOnTheStartSide) {
  // A closed room (walls all round), unknown space above its top wall. A
  // goal on the top wall snaps to the unknown side (nearer), which the start
  // cannot reach: the path ends at the nearest reachable cell instead, inside.
  std::vector<std::string> rows(30, std::string(30, '?'));
  for (int r = 10; r < 30; ++r) rows[r] = std::string(30, '.');
  for (int x = 0; x < 30; ++x) rows[10][x] = rows[29][x] = '#';
  for (int r = 10; r < 30; ++r) rows[r][0] = rows[r][29] = '#';
  const GridMap m = make_map(rows, 0.1);  // row 10 is y = 19
  AstarConfig c;
  c.inflation_radius = 0.25;
  Astar a(c);
  const hal::Vec2 goal = centre(m, 15, 19);
  const auto p = a.plan(m, centre(m, 15, 5), goal);
  ASSERT_TRUE(p);
  const auto end = p->points.back();
  EXPECT_LT(end.y, goal.y);                                     // inside the room
  EXPECT_NEAR(std::hypot(end.x - goal.x, end.y - goal.y), 0.3, 1e-9);  // 2 cells blocked, the third
  // A pocket: an unknown hole inside a closed box of furniture, the goal in it.
  std::vector<std::string> room(30, std::string(30, '.'));
  for (int r = 10; r < 17; ++r)
    for (int x = 10; x < 17; ++x) room[r][x] = (r == 10 || r == 16 || x == 10 || x == 16) ? '#' : '?';
  const GridMap f = make_map(room, 0.1);
  const hal::Vec2 inside = centre(f, 13, 16);
  const auto q = a.plan(f, centre(f, 2, 2), inside);
  ASSERT_TRUE(q);
  const auto qe = q->points.back();
  const CellIndex qc = f.to_cell(qe.x, qe.y);
  EXPECT_TRUE(qc.x < 10 || qc.x > 16 || qc.y < 13 || qc.y > 19);  // outside the box
  EXPECT_LE(std::hypot(qe.x - inside.x, qe.y - inside.y), 1.0 + 1e-9);
  // Nothing reachable within 1 m: still no path.
  std::vector<std::string> far(30, std::string(30, '.'));
  for (int r = 5; r < 25; ++r)
    for (int x = 5; x < 25; ++x) far[r][x] = (r == 5 || r == 24 || x == 5 || x == 24) ? '#' : '?';
  const GridMap g = make_map(far, 0.1);
  EXPECT_FALSE(a.plan(g, centre(g, 1, 1), centre(g, 15, 15)));
}

TEST(Astar, ShortcutKeepsClearance) {
  std::vector<std::string> rows(30, std::string(40, '.'));
  for (int r = 8; r < 30; ++r) rows[r][20] = '#';  // a wall from y = 0 to 21
  const GridMap m = make_map(rows, 0.1);
  Astar a(AstarConfig{});
  const auto p = a.plan(m, centre(m, 2, 2), centre(m, 37, 2));
  ASSERT_TRUE(p);
  const auto s = shortcut_path(m, p->points, 0.35);
  EXPECT_LT(s.size(), 6u);
  EXPECT_GE(s.size(), 3u);
  std::vector<uint8_t> g;
  inflate_grid(m, 0.35, true, g);
  for (size_t i = 1; i < s.size(); ++i) EXPECT_TRUE(segment_clear(m, g, s[i - 1], s[i]));
}

// Astar::shortcut reuses the grid its last plan() inflated: after a plan on
// another map (here a wall gone and one added), the shortcut must be that of
// the new map, as shortcut_path computes it from scratch.
static bool same_points(const std::vector<hal::Vec2>& a, const std::vector<hal::Vec2>& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i].x != b[i].x || a[i].y != b[i].y) return false;
  return true;
}

TEST(Astar, ShortcutOnThePlannedGridEqualsShortcutPath) {
  std::vector<std::string> rows(30, std::string(40, '.'));
  for (int r = 8; r < 30; ++r) rows[r][20] = '#';
  const GridMap first = make_map(rows, 0.1);
  for (int r = 8; r < 30; ++r) rows[r][20] = '.';
  for (int r = 0; r < 22; ++r) rows[r][12] = '#';
  for (int c = 25; c < 40; ++c) rows[14][c] = '?';
  const GridMap second = make_map(rows, 0.1);
  for (const bool unknown_free : {true, false}) {
    AstarConfig cfg;
    cfg.unknown_is_free = unknown_free;
    Astar a(cfg);
    const auto p1 = a.plan(first, centre(first, 2, 2), centre(first, 37, 2));
    ASSERT_TRUE(p1);
    EXPECT_TRUE(same_points(a.shortcut(first, p1->points), shortcut_path(first, p1->points, cfg.inflation_radius)));
    const auto p2 = a.plan(second, centre(second, 2, 2), centre(second, 37, 27));
    ASSERT_TRUE(p2);
    const auto expect = shortcut_path(second, p2->points, cfg.inflation_radius);
    EXPECT_TRUE(same_points(a.shortcut(second, p2->points), expect));
    EXPECT_FALSE(same_points(shortcut_path(first, p2->points, cfg.inflation_radius), expect));  // a stale grid differs
  }
}

TEST(DistanceField, MatchesBruteForce) {
  const GridMap m = make_map({
      "..........",
      "..#.......",
      "..##......",
      ".......#..",
      "..........",
  }, 0.5);
  DistanceField df;
  df.build(m);
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x) {
      double best = 1e9;
      for (int yy = 0; yy < m.height(); ++yy)
        for (int xx = 0; xx < m.width(); ++xx)
          if ((m.at({xx, yy}) == Cell::Occupied) != (m.at({x, y}) == Cell::Occupied))
            best = std::min(best, std::hypot(double(xx - x), double(yy - y)) * 0.5);
      const double expect = m.at({x, y}) == Cell::Occupied ? -best : best;
      EXPECT_NEAR(df.at_cell({x, y}), expect, 1e-9) << x << "," << y;
    }
}
