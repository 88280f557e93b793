// Geometric exploration candidates after the paper's appendix: boundary gaps
// of the room rectangles, the exterior-free-space test, ray extension into
// the feasible sectors, merging, and the two-known-rooms filter.
#include "onboard/exploration/geometric_candidates.hpp"

#include <algorithm>
#include <cmath>

#include "onboard/exploration/ray_sectors.hpp"

namespace dvlc::onboard {
namespace {

// Cells of exterior observed free space (free, outside every region) that
// belong to a cluster of at least min_cluster_cells, cells joined when their
// centres are within tau_c.
std::vector<uint8_t> exterior_free_clusters(const GridMap& map, const RoomSegmentation& rooms,
                                            const CandidateConfig& cfg) {
  const int w = map.width(), h = map.height();
  const size_t n = static_cast<size_t>(w) * h;
  const std::vector<Cell>& cells = map.cells();
  std::vector<uint8_t> out(n, 0);
  std::vector<uint8_t> seen(n, 0);
  auto exterior = [&](size_t i) { return cells[i] == Cell::Free && rooms.labels[i] < 0; };
  const double rc = cfg.tau_c / map.resolution();
  const int ri = static_cast<int>(std::floor(rc + 1e-9));
  std::vector<std::pair<int, int>> offsets;
  for (int dy = -ri; dy <= ri; ++dy)
    for (int dx = -ri; dx <= ri; ++dx)
      if ((dx || dy) && dx * dx + dy * dy <= rc * rc + 1e-9) offsets.emplace_back(dx, dy);
  if (offsets.empty()) offsets = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};
  std::vector<uint32_t> cluster, stack;
  for (size_t s = 0; s < n; ++s) {
    if (seen[s] || !exterior(s)) continue;
    cluster.clear();
    stack.assign(1, static_cast<uint32_t>(s));
    seen[s] = 1;
    while (!stack.empty()) {
      const uint32_t i = stack.back();
      stack.pop_back();
      cluster.push_back(i);
      const int x = static_cast<int>(i % w), y = static_cast<int>(i / w);
      for (auto [dx, dy] : offsets) {
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        const size_t j = static_cast<size_t>(ny) * w + nx;
        if (seen[j] || !exterior(j)) continue;
        seen[j] = 1;
        stack.push_back(static_cast<uint32_t>(j));
      }
    }
    if (static_cast<int>(cluster.size()) >= cfg.min_cluster_cells)
      for (uint32_t i : cluster) out[i] = 1;
  }
  return out;
}

bool near_exterior(const GridMap& map, const std::vector<uint8_t>& ext, hal::Vec2 k, double tau_p) {
  const CellIndex c0 = map.to_cell(k.x - tau_p, k.y - tau_p), c1 = map.to_cell(k.x + tau_p, k.y + tau_p);
  for (int y = std::max(0, c0.y); y <= std::min(map.height() - 1, c1.y); ++y)
    for (int x = std::max(0, c0.x); x <= std::min(map.width() - 1, c1.x); ++x) {
      if (!ext[map.index({x, y})]) continue;
      const hal::Vec2 p = map.to_world({x, y});
      if (std::hypot(p.x - k.x, p.y - k.y) <= tau_p) return true;
    }
  return false;
}

// A raw opening on one boundary of a room rectangle.
struct RawOpening {
  hal::Vec2 k;
  hal::Vec2 normal;  // outward
};

// Occupied cells within tau_w of one boundary, projected onto it; gaps of
// g_min..g_max between consecutive projections. `vertical` boundaries run
// along y. `edge` is the boundary line in cell units (a cell edge).
// (The paper's k_j lies on the rectangle's edge; we put it on the wall line
// found in the band, which is the same place when the region reaches its
// walls and stays right when the region bulges a cell into a doorway.)
void boundary_gaps(const GridMap& map, const RoomRegion& r, bool vertical, int edge, double out_sign,
                   const CandidateConfig& cfg, std::vector<RawOpening>& out) {
  const double res = map.resolution();
  const double tw = cfg.tau_w / res;
  const int pad = static_cast<int>(std::ceil(tw));
  const int a0 = (vertical ? r.min_y : r.min_x) - pad, a1 = (vertical ? r.max_y : r.max_x) + pad;
  const int b0 = static_cast<int>(std::ceil(edge - tw - 0.5 - 1e-9));
  const int b1 = static_cast<int>(std::floor(edge + tw - 0.5 + 1e-9));
  std::vector<int> occ;          // sorted projected coordinates
  std::vector<double> occ_perp;  // mean perpendicular cell coordinate of each
  for (int a = a0; a <= a1; ++a) {
    int n = 0;
    double sum = 0;
    for (int b = b0; b <= b1; ++b) {
      const CellIndex c = vertical ? CellIndex{b, a} : CellIndex{a, b};
      if (map.at(c) == Cell::Occupied) {
        ++n;
        sum += b + 0.5;
      }
    }
    if (n) {
      occ.push_back(a);
      occ_perp.push_back(sum / n);
    }
  }
  const GridSpec& g = map.spec();
  for (size_t j = 0; j + 1 < occ.size(); ++j) {
    const double opening = (occ[j + 1] - occ[j] - 1) * res;
    if (opening < cfg.g_min - 1e-9 || opening > cfg.g_max + 1e-9) continue;
    const double mid = (occ[j] + 1 + occ[j + 1]) / 2.0;  // cell units, along the boundary
    // Across the boundary the opening sits on the wall line: the mean of its
    // two jambs, which is the rectangle's edge when the wall is on it.
    const double perp = (occ_perp[j] + occ_perp[j + 1]) / 2.0;
    RawOpening o;
    if (vertical) {
      o.k = {g.origin_x + perp * res, g.origin_y + mid * res};
      o.normal = {out_sign, 0};
    } else {
      o.k = {g.origin_x + mid * res, g.origin_y + perp * res};
      o.normal = {0, out_sign};
    }
    out.push_back(o);
  }
}

// The region on the far side of an opening, -1 when none is met within reach.
int region_beyond(const GridMap& map, const RoomSegmentation& rooms, const RawOpening& o, int own, double reach) {
  const double step = map.resolution() * 0.5;
  for (double d = step; d <= reach; d += step) {
    const int l = rooms.label_at(map, map.to_cell(o.k.x + d * o.normal.x, o.k.y + d * o.normal.y));
    if (l >= 0 && l != own) return l;
  }
  return -1;
}

}  // namespace

std::vector<Candidate> extract_geometric_candidates(const GridMap& map, const RoomSegmentation& rooms,
                                                    const CandidateConfig& cfg) {
  std::vector<Candidate> all;
  if (rooms.rooms.empty() || rooms.labels.size() != map.cells().size()) return all;
  const std::vector<uint8_t> ext = exterior_free_clusters(map, rooms, cfg);
  for (const RoomRegion& r : rooms.rooms) {
    std::vector<RawOpening> raw;
    boundary_gaps(map, r, false, r.max_y + 1, +1, cfg, raw);  // top
    boundary_gaps(map, r, false, r.min_y, -1, cfg, raw);      // bottom
    boundary_gaps(map, r, true, r.min_x, -1, cfg, raw);       // left
    boundary_gaps(map, r, true, r.max_x + 1, +1, cfg, raw);   // right
    for (const RawOpening& o : raw) {
      if (!near_exterior(map, ext, o.k, cfg.tau_p)) continue;  // map noise or an incomplete wall
      // An opening whose far side is another known room only joins two
      // known rooms unless unknown space is reachable through it without
      // crossing that room (the far room's own openings speak for it).
      const bool joins = region_beyond(map, rooms, o, r.id, cfg.tau_w + cfg.tau_p + map.resolution()) >= 0;
      const RayBlock block = joins ? RayBlock{&rooms.labels, r.id, o.normal} : RayBlock{};
      const std::vector<SectorTarget> sectors = sector_targets(map, o.k, cfg, block);
      Candidate c;
      c.raw = o.k;
      c.room_id = r.id;
      if (sectors.empty()) {
        if (joins) continue;
        c.position = o.k;  // observed free space outside the rooms, but no unknown in reach
        all.push_back(c);
        continue;
      }
      for (const SectorTarget& s : sectors) {
        c.position = s.target;
        all.push_back(c);
      }
    }
  }
  std::vector<Candidate> out = merge_candidates(all, cfg.tau_m);
  for (size_t i = 0; i < out.size(); ++i) out[i].id = static_cast<int>(i);
  return out;
}

std::vector<Candidate> fuse_candidates(std::vector<Candidate> local, const std::vector<Candidate>& received,
                                       double tau_dist) {
  for (const Candidate& o : received) {
    bool far = true;
    for (const Candidate& k : local)
      if (std::hypot(o.position.x - k.position.x, o.position.y - k.position.y) <= tau_dist) {
        far = false;
        break;
      }
    if (far) local.push_back(o);
  }
  for (size_t i = 0; i < local.size(); ++i) local[i].id = static_cast<int>(i);
  return local;
}

}  // namespace dvlc::onboard
