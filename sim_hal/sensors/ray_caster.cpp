#include "sim_hal/sensors/ray_caster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

RayCaster::RayCaster(const ObstacleMap& map) : map_(map) {}

void RayCaster::cast(Vec2 o, Vec2 d, double max_range, PrimMask mask, std::vector<RayHit>& out) {
  out.clear();
  ++stats_.rays;
  const auto& prims = map_.prims();
  if (stamp_.size() != prims.size()) {
    stamp_.assign(prims.size(), 0);
    epoch_ = 0;
  }
  if (++epoch_ == 0) {
    std::fill(stamp_.begin(), stamp_.end(), 0);
    epoch_ = 1;
  }
  const int nx = map_.nx(), ny = map_.ny();
  if (nx == 0) return;
  const double cs = ObstacleMap::kCellSize;
  const double gx = o.x - map_.origin_x(), gy = o.y - map_.origin_y();
  const double W = nx * cs, H = ny * cs;
  // Clip the ray to the grid rectangle.
  double t0 = 0, t1 = max_range;
  auto clip = [&](double p, double dd, double lim) {
    if (std::abs(dd) < 1e-15) return p >= 0 && p <= lim;
    double a = (0 - p) / dd, b = (lim - p) / dd;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    return t0 <= t1;
  };
  if (!clip(gx, d.x, W) || !clip(gy, d.y, H)) return;
  const double sx = gx + d.x * t0, sy = gy + d.y * t0;
  int ix = std::clamp(static_cast<int>(sx / cs), 0, nx - 1);
  int iy = std::clamp(static_cast<int>(sy / cs), 0, ny - 1);
  const int stepx = d.x > 0 ? 1 : -1, stepy = d.y > 0 ? 1 : -1;
  double tmx = kInf, tmy = kInf, tdx = kInf, tdy = kInf;
  if (d.x != 0) {
    tmx = ((ix + (d.x > 0 ? 1 : 0)) * cs - gx) / d.x;
    tdx = cs / std::abs(d.x);
  }
  if (d.y != 0) {
    tmy = ((iy + (d.y > 0 ? 1 : 0)) * cs - gy) / d.y;
    tdy = cs / std::abs(d.y);
  }
  double block = kInf;
  const float full = static_cast<float>(kWallHeight) - 1e-3f;
  for (;;) {
    ++stats_.cells;
    for (uint32_t i : map_.cell(ix, iy)) {
      if (stamp_[i] == epoch_) continue;
      stamp_[i] = epoch_;
      const Primitive& p = prims[i];
      if (!(p.kind & mask)) continue;
      ++stats_.box_tests;
      const auto iv = intersect_ray_box(o, d, p.box);
      if (!iv || iv->t_in > max_range) continue;
      out.push_back({static_cast<float>(iv->t_in), static_cast<float>(iv->t_out), p.z0, p.z1, i,
                     static_cast<uint8_t>(iv->face)});
      if (p.z0 <= 0.0f && p.z1 >= full) block = std::min(block, iv->t_in);
    }
    const double t_exit = std::min(tmx, tmy);
    if (block <= t_exit || t_exit > t1) break;
    if (tmx < tmy) {
      ix += stepx;
      tmx += tdx;
      if (ix < 0 || ix >= nx) break;
    } else {
      iy += stepy;
      tmy += tdy;
      if (iy < 0 || iy >= ny) break;
    }
  }
  // Insertion sort (lists are short), then drop what lies behind the blocker.
  for (size_t i = 1; i < out.size(); ++i) {
    RayHit h = out[i];
    size_t j = i;
    while (j > 0 && out[j - 1].t_in > h.t_in) {
      out[j] = out[j - 1];
      --j;
    }
    out[j] = h;
  }
  if (block < kInf)
    while (!out.empty() && out.back().t_in > block + 1e-4) out.pop_back();
}

double RayCaster::resolve(const std::vector<RayHit>& hits, double h, double t, int* hit_index) {
  double best = t < 0 ? h / -t : t > 0 ? (kWallHeight - h) / t : kInf;
  int best_i = -1;
  for (size_t i = 0; i < hits.size(); ++i) {
    const RayHit& r = hits[i];
    if (r.t_in >= best) break;
    double lo, hi;
    if (t == 0) {
      if (h < r.z0 || h > r.z1) continue;
      lo = -kInf;
      hi = kInf;
    } else {
      lo = (r.z0 - h) / t;
      hi = (r.z1 - h) / t;
      if (lo > hi) std::swap(lo, hi);
    }
    const double enter = std::max<double>(r.t_in, lo), leave = std::min<double>(r.t_out, hi);
    if (enter <= leave && enter < best) {
      best = enter;
      best_i = static_cast<int>(i);
    }
  }
  if (hit_index) *hit_index = best_i;
  return best;
}

std::optional<RayHit> RayCaster::first_at_height(Vec2 o, Vec2 d, double z, double max_range, PrimMask mask) {
  std::vector<RayHit> hits;
  cast(o, d, max_range, mask, hits);
  for (const auto& h : hits)
    if (z >= h.z0 && z <= h.z1) return h;
  return std::nullopt;
}

}  // namespace dvlc::sim
