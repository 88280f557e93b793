#include "onboard/exploration/ray_sectors.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace dvlc::onboard {

RayHit cast_to_unknown(const GridMap& map, hal::Vec2 p, double theta, double r_max, RayBlock block) {
  const double step = map.resolution() * 0.5;
  const double c = std::cos(theta), s = std::sin(theta);
  const CellIndex start = map.to_cell(p.x, p.y);
  CellIndex last{-1, -1};
  for (double r = 0; r <= r_max; r += step) {
    const CellIndex ci = map.to_cell(p.x + r * c, p.y + r * s);
    if (ci == last) continue;
    last = ci;
    if (!map.in_bounds(ci)) return {};
    const Cell v = map.at(ci);
    if (block.labels) {
      const int l = (*block.labels)[map.index(ci)];
      if (l >= 0 && l != block.own_room) return {};
    }
    if (v == Cell::Occupied) {
      if (ci == start) continue;  // the origin sits on a wall line: look past its own cell
      return {};
    }
    if (v == Cell::Unknown) return {true, r};
  }
  return {};
}

std::vector<SectorTarget> sector_targets(const GridMap& map, hal::Vec2 p, const CandidateConfig& cfg, RayBlock block) {
  const int n = std::max(4, cfg.n_rays);
  std::vector<RayHit> hits(static_cast<size_t>(n));
  auto theta = [&](int l) { return 2.0 * std::numbers::pi * l / n; };
  int n_feasible = 0;
  for (int l = 0; l < n; ++l) {
    const bool half = block.outward.x != 0 || block.outward.y != 0;
    if (half && std::cos(theta(l)) * block.outward.x + std::sin(theta(l)) * block.outward.y <= 1e-9) continue;
    hits[static_cast<size_t>(l)] = cast_to_unknown(map, p, theta(l), cfg.r_max, block);
    n_feasible += hits[static_cast<size_t>(l)].feasible;
  }
  std::vector<SectorTarget> out;
  auto emit = [&](int first, int len) {
    if (len < std::max(1, cfg.min_sector_rays)) return;
    const int mid = (first + len / 2) % n;
    const RayHit& h = hits[static_cast<size_t>(mid)];
    SectorTarget t;
    t.theta_mid = theta(mid);
    t.r_hit = h.r_hit;
    t.rays = len;
    t.target = {p.x + cfg.alpha * h.r_hit * std::cos(t.theta_mid), p.y + cfg.alpha * h.r_hit * std::sin(t.theta_mid)};
    out.push_back(t);
  };
  if (n_feasible == 0) return out;
  if (n_feasible == n) {  // open all round: the deepest direction represents it
    int best = 0;
    for (int l = 1; l < n; ++l)
      if (hits[static_cast<size_t>(l)].r_hit > hits[static_cast<size_t>(best)].r_hit) best = l;
    emit((best - n / 2 + n) % n, n);
    return out;
  }
  // Start at a sector's first ray so that a sector wrapping past 0 stays whole.
  int start = 0;
  while (!(hits[static_cast<size_t>(start)].feasible && !hits[static_cast<size_t>((start + n - 1) % n)].feasible))
    ++start;
  int l = 0;
  while (l < n) {
    const int i = (start + l) % n;
    if (!hits[static_cast<size_t>(i)].feasible) {
      ++l;
      continue;
    }
    int len = 0;
    while (l + len < n && hits[static_cast<size_t>((start + l + len) % n)].feasible) ++len;
    emit(i, len);
    l += len;
  }
  return out;
}

std::vector<Candidate> merge_candidates(const std::vector<Candidate>& in, double tau_m) {
  std::vector<Candidate> out;
  for (const Candidate& c : in) {
    bool dup = false;
    for (const Candidate& k : out)
      if (std::hypot(c.position.x - k.position.x, c.position.y - k.position.y) < tau_m) {
        dup = true;
        break;
      }
    if (!dup) out.push_back(c);
  }
  return out;
}

}  // namespace dvlc::onboard
