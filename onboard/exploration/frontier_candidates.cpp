// Frontier fallback candidates and the greedy baseline's expected coverage.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "onboard/exploration/geometric_candidates.hpp"
#include "onboard/exploration/ray_sectors.hpp"

namespace dvlc::onboard {

std::vector<Candidate> frontier_candidates(const GridMap& map, const CandidateConfig& cfg) {
  const int w = map.width(), h = map.height();
  const size_t n = static_cast<size_t>(w) * h;
  const std::vector<Cell>& cells = map.cells();
  auto unknown = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < w && y < h && cells[static_cast<size_t>(y) * w + x] == Cell::Unknown;
  };
  std::vector<uint8_t> frontier(n, 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const size_t i = static_cast<size_t>(y) * w + x;
      if (cells[i] == Cell::Free && (unknown(x + 1, y) || unknown(x - 1, y) || unknown(x, y + 1) || unknown(x, y - 1)))
        frontier[i] = 1;
    }
  std::vector<Candidate> all;
  std::vector<uint32_t> cluster, stack;
  for (size_t s = 0; s < n; ++s) {
    if (frontier[s] != 1) continue;
    cluster.clear();
    stack.assign(1, static_cast<uint32_t>(s));
    frontier[s] = 2;
    double sx = 0, sy = 0;
    while (!stack.empty()) {
      const uint32_t i = stack.back();
      stack.pop_back();
      cluster.push_back(i);
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      sx += x;
      sy += y;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const size_t j = static_cast<size_t>(ny) * w + nx;
          if (frontier[j] != 1) continue;
          frontier[j] = 2;
          stack.push_back(static_cast<uint32_t>(j));
        }
    }
    if (static_cast<int>(cluster.size()) < cfg.min_cluster_cells) continue;
    // The cluster's cell nearest its centroid is the raw point.
    const double cx = sx / cluster.size(), cy = sy / cluster.size();
    uint32_t best = cluster.front();
    double best_d = 1e300;
    for (uint32_t i : cluster) {
      const double d = std::hypot(static_cast<double>(i % w) - cx, static_cast<double>(i / w) - cy);
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    Candidate c;
    c.raw = map.to_world({static_cast<int>(best % w), static_cast<int>(best / w)});
    const std::vector<SectorTarget> sectors = sector_targets(map, c.raw, cfg);
    if (sectors.empty()) {
      c.position = c.raw;
      all.push_back(c);
    }
    for (const SectorTarget& t : sectors) {
      c.position = t.target;
      all.push_back(c);
    }
  }
  std::vector<Candidate> out = merge_candidates(all, cfg.tau_m);
  for (size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  return out;
}

double expected_coverage(const GridMap& map, hal::Vec2 p, double radius) {
  const double res = map.resolution();
  const int rc = static_cast<int>(std::ceil(radius / res)) + 1;
  const CellIndex o = map.to_cell(p.x, p.y);
  const int side = 2 * rc + 1;
  std::vector<uint8_t> seen(static_cast<size_t>(side) * side, 0);
  // Enough rays that neighbouring rays are at most one cell apart at the rim.
  const int n_rays = std::max(64, static_cast<int>(std::ceil(2 * std::numbers::pi * radius / res)));
  const double step = res * 0.5;
  int count = 0;
  for (int l = 0; l < n_rays; ++l) {
    const double th = 2 * std::numbers::pi * l / n_rays, c = std::cos(th), s = std::sin(th);
    for (double r = 0; r <= radius; r += step) {
      const CellIndex ci = map.to_cell(p.x + r * c, p.y + r * s);
      if (!map.in_bounds(ci)) break;
      const Cell v = map.at(ci);
      if (v == Cell::Occupied) break;
      if (v != Cell::Unknown) continue;
      const size_t k = static_cast<size_t>(ci.y - o.y + rc) * side + (ci.x - o.x + rc);
      if (k < seen.size() && !seen[k]) {
        seen[k] = 1;
        ++count;
      }
    }
  }
  return count;
}

}  // namespace dvlc::onboard
