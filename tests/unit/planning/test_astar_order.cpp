// Astar's open list (one entry per node, decrease-key) against the textbook
// one it replaced: std::priority_queue with a push per improvement and stale
// entries skipped, same node order (f, then h, then index). On random maps
// with ties everywhere (unit and unknown costs, octile distances) both must
// expand the same number of nodes and return the same cells.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <queue>
#include <random>

#include "onboard/planning/astar.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

struct RefNode {
  double f, h;
  uint32_t idx;
  bool operator<(const RefNode& o) const {
    if (f != o.f) return f > o.f;
    if (h != o.h) return h > o.h;
    return idx > o.idx;
  }
};

double octile(int dx, int dy) {
  dx = std::abs(dx);
  dy = std::abs(dy);
  return (std::max(dx, dy) - std::min(dx, dy)) + 1.4142135623730951 * std::min(dx, dy);
}

// The search of Astar::plan with the old open list, for free start and goal
// cells; the cells of the path (empty when none) and the expansions.
std::vector<size_t> reference(const GridMap& map, const AstarConfig& cfg, CellIndex s, CellIndex t, size_t& expansions) {
  std::vector<uint8_t> inf;
  inflate_grid(map, cfg.inflation_radius, cfg.unknown_is_free, inf);
  const int w = map.width(), h = map.height();
  const size_t n = static_cast<size_t>(w) * h;
  std::vector<double> g(n, 1e300);
  std::vector<int32_t> parent(n, -1);
  std::vector<uint8_t> closed(n, 0);
  const double res = map.resolution();
  const auto heur = [&](int x, int y) { return res * octile(t.x - x, t.y - y); };
  std::priority_queue<RefNode> open;
  const size_t si = map.index(s), ti = map.index(t);
  g[si] = 0;
  open.push({heur(s.x, s.y), heur(s.x, s.y), static_cast<uint32_t>(si)});
  static constexpr int kDx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static constexpr int kDy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  expansions = 0;
  while (!open.empty()) {
    const RefNode cur = open.top();
    open.pop();
    if (closed[cur.idx]) continue;
    closed[cur.idx] = 1;
    if (cur.idx == ti) {
      std::vector<size_t> cells;
      for (int64_t i = static_cast<int64_t>(ti); i >= 0; i = parent[i]) cells.push_back(static_cast<size_t>(i));
      std::reverse(cells.begin(), cells.end());
      return cells;
    }
    ++expansions;
    const int cx = static_cast<int>(cur.idx % w), cy = static_cast<int>(cur.idx / w);
    for (int k = 0; k < 8; ++k) {
      const int nx = cx + kDx[k], ny = cy + kDy[k];
      if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
      const size_t ni = static_cast<size_t>(ny) * w + nx;
      if (closed[ni] || inf[ni] == kInflatedBlocked) continue;
      const bool diag = k >= 4;
      if (diag && (inf[static_cast<size_t>(cy) * w + nx] == kInflatedBlocked ||
                   inf[static_cast<size_t>(ny) * w + cx] == kInflatedBlocked))
        continue;
      double step = diag ? 1.4142135623730951 * res : res;
      if (inf[ni] == kInflatedUnknown) step *= cfg.unknown_cost;
      const double ng = g[cur.idx] + step;
      if (ng < g[ni]) {
        g[ni] = ng;
        parent[ni] = static_cast<int32_t>(cur.idx);
        const double hn = heur(nx, ny);
        open.push({ng + hn, hn, static_cast<uint32_t>(ni)});
      }
    }
  }
  return {};
}

}  // namespace

TEST(AstarOrder, SameExpansionsAndCellsAsPriorityQueueWithStaleEntries) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  int compared = 0;
  for (int trial = 0; trial < 60; ++trial) {
    GridSpec spec;
    spec.resolution = 0.1;
    spec.width = 30 + trial % 25;
    spec.height = 20 + (trial * 3) % 23;
    GridMap m(spec);
    const double p_occ = 0.03 * (trial % 6), p_unk = 0.1 * (trial % 4);
    for (int y = 0; y < spec.height; ++y)
      for (int x = 0; x < spec.width; ++x)
        m.set({x, y}, u(rng) < p_occ ? Cell::Occupied : u(rng) < p_unk ? Cell::Unknown : Cell::Free);
    AstarConfig cfg;
    cfg.inflation_radius = trial % 3 == 0 ? 0.0 : 0.1 * (trial % 3);
    cfg.unknown_cost = trial % 2 ? 2.0 : 1.0;
    std::vector<uint8_t> inf;
    inflate_grid(m, cfg.inflation_radius, cfg.unknown_is_free, inf);
    std::uniform_int_distribution<int> ux(0, spec.width - 1), uy(0, spec.height - 1);
    for (int q = 0; q < 5; ++q) {
      const CellIndex s{ux(rng), uy(rng)}, t{ux(rng), uy(rng)};
      if (inf[m.index(s)] == kInflatedBlocked || inf[m.index(t)] == kInflatedBlocked || s == t) continue;
      size_t ref_exp = 0;
      const auto cells = reference(m, cfg, s, t, ref_exp);
      if (cells.empty()) continue;  // unreachable: plan() then searches near the goal
      Astar astar(cfg);
      const auto path = astar.plan(m, m.to_world(s), m.to_world(t));
      ASSERT_TRUE(path.has_value());
      EXPECT_EQ(astar.last_expansions(), ref_exp) << trial << "/" << q;
      ASSERT_EQ(path->points.size(), cells.size()) << trial << "/" << q;
      for (size_t i = 0; i < cells.size(); ++i) {
        const hal::Vec2 c = m.to_world({static_cast<int>(cells[i] % spec.width), static_cast<int>(cells[i] / spec.width)});
        EXPECT_EQ(path->points[i].x, c.x);
        EXPECT_EQ(path->points[i].y, c.y);
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}
