#include "onboard/planning/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dvlc::onboard {
namespace {

constexpr double kInf = 1e20;

// One-dimensional squared distance transform of sampled function f (lower
// envelope of parabolas; kInf entries are "no feature", handled by the
// arithmetic since kInf is finite). v and z are scratch.
void dt_1d(const double* f, int n, double* out, std::vector<int>& v, std::vector<double>& z) {
  v.assign(n, 0);
  z.assign(n + 1, 0);
  int k = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + double(q) * q) - (f[v[k]] + double(v[k]) * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    out[q] = std::min(kInf, dq * dq + f[v[k]]);
  }
}

}  // namespace

// The column pass on a binary grid is the squared distance to the nearest
// feature in the same column (the lower envelope of parabolas over 0 / kInf
// samples, exactly): one sweep down and one up, row by row. The row pass
// needs the envelope (dt_1d).
std::vector<double> squared_distance_transform(const std::vector<uint8_t>& feature, int w, int h) {
  std::vector<double> g(static_cast<size_t>(w) * h);
  constexpr int kNone = std::numeric_limits<int>::max() / 2;  // no feature in the column so far
  std::vector<int> down(static_cast<size_t>(w) * h), run(w, kNone);
  for (int y = 0; y < h; ++y) {
    const uint8_t* f = feature.data() + static_cast<size_t>(y) * w;
    int* d = down.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) d[x] = run[x] = f[x] ? 0 : std::min(kNone, run[x] + 1);
  }
  std::fill(run.begin(), run.end(), kNone);
  for (int y = h - 1; y >= 0; --y) {
    const uint8_t* f = feature.data() + static_cast<size_t>(y) * w;
    const int* d = down.data() + static_cast<size_t>(y) * w;
    double* out = g.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      run[x] = f[x] ? 0 : std::min(kNone, run[x] + 1);
      const int n = std::min(d[x], run[x]);
      out[x] = n >= kNone ? kInf : double(n) * n;
    }
  }
  std::vector<double> row(w), rowout(w);
  std::vector<int> v;
  std::vector<double> z;
  for (int y = 0; y < h; ++y) {
    std::copy(g.begin() + static_cast<size_t>(y) * w, g.begin() + static_cast<size_t>(y + 1) * w, row.begin());
    dt_1d(row.data(), w, rowout.data(), v, z);
    std::copy(rowout.begin(), rowout.end(), g.begin() + static_cast<size_t>(y) * w);
  }
  return g;
}

bool occupied_near(const GridMap& map, hal::Vec2 p, double r) {
  const CellIndex lo = map.to_cell(p.x - r, p.y - r), hi = map.to_cell(p.x + r, p.y + r);
  for (int y = std::max(0, lo.y); y <= std::min(map.height() - 1, hi.y); ++y)
    for (int x = std::max(0, lo.x); x <= std::min(map.width() - 1, hi.x); ++x) {
      if (map.cells()[map.index({x, y})] != Cell::Occupied) continue;
      const hal::Vec2 c = map.to_world({x, y});
      if ((c.x - p.x) * (c.x - p.x) + (c.y - p.y) * (c.y - p.y) <= r * r) return true;
    }
  return false;
}

double clearance_within(const GridMap& map, hal::Vec2 p, double r) {
  const CellIndex lo = map.to_cell(p.x - r, p.y - r), hi = map.to_cell(p.x + r, p.y + r);
  double best2 = r * r;
  for (int y = std::max(0, lo.y); y <= std::min(map.height() - 1, hi.y); ++y)
    for (int x = std::max(0, lo.x); x <= std::min(map.width() - 1, hi.x); ++x) {
      if (map.cells()[map.index({x, y})] != Cell::Occupied) continue;
      const hal::Vec2 c = map.to_world({x, y});
      best2 = std::min(best2, (c.x - p.x) * (c.x - p.x) + (c.y - p.y) * (c.y - p.y));
    }
  return std::sqrt(best2);
}

void DistanceField::build(const GridMap& map, bool unknown_is_occupied) {
  build_window(map, {0, 0}, map.width(), map.height(), unknown_is_occupied);
}

void DistanceField::build_window(const GridMap& map, CellIndex lo, int w, int h, bool unknown_is_occupied) {
  const int x1 = std::min(map.width(), lo.x + w), y1 = std::min(map.height(), lo.y + h);
  x0_ = std::max(0, lo.x);
  y0_ = std::max(0, lo.y);
  w_ = std::max(0, x1 - x0_);
  h_ = std::max(0, y1 - y0_);
  res_ = map.resolution();
  ox_ = map.spec().origin_x + x0_ * res_;
  oy_ = map.spec().origin_y + y0_ * res_;
  d_.assign(static_cast<size_t>(w_) * h_, kFar);
  any_obstacle_ = false;
  if (empty()) return;
  std::vector<uint8_t> occ(d_.size());
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const Cell c = map.at({x0_ + x, y0_ + y});
      const bool o = c == Cell::Occupied || (unknown_is_occupied && c == Cell::Unknown);
      occ[static_cast<size_t>(y) * w_ + x] = o;
      any_obstacle_ = any_obstacle_ || o;
    }
  if (!any_obstacle_) return;
  const auto to_occ = squared_distance_transform(occ, w_, h_);
  for (size_t i = 0; i < d_.size(); ++i)
    if (!occ[i]) d_[i] = std::sqrt(to_occ[i]) * res_;
  fill_depths(occ);
}

// Inside obstacles: minus the distance to the nearest non-occupied cell. A
// cell with a non-occupied 4-neighbour is one cell deep (the smallest
// distance there is); the few others (thick obstacles) are searched ring by
// ring, or, when there are many, all get the transform of the free cells.
// Every way gives the exact squared distance, so the same values.
void DistanceField::fill_depths(const std::vector<uint8_t>& occ) {
  constexpr size_t kMaxSearched = 256;
  std::vector<int> deep;
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const size_t i = static_cast<size_t>(y) * w_ + x;
      if (!occ[i]) continue;
      const bool edge = (x > 0 && !occ[i - 1]) || (x + 1 < w_ && !occ[i + 1]) || (y > 0 && !occ[i - w_]) ||
                        (y + 1 < h_ && !occ[i + w_]);
      if (edge)
        d_[i] = -res_;  // -sqrt(1) * res_
      else
        deep.push_back(static_cast<int>(i));
    }
  if (deep.empty()) return;
  const auto depth = [&](size_t i, double d2) { d_[i] = d2 >= 0.5 * kInf ? -kFar : -std::sqrt(d2) * res_; };
  if (deep.size() > kMaxSearched) {
    std::vector<uint8_t> fre(occ.size());
    for (size_t i = 0; i < occ.size(); ++i) fre[i] = !occ[i];
    const auto to_free = squared_distance_transform(fre, w_, h_);
    for (int i : deep) depth(static_cast<size_t>(i), to_free[static_cast<size_t>(i)]);
    return;
  }
  for (int i : deep) {
    const int cx = i % w_, cy = i / w_;
    long best = -1;
    // Ring r holds the cells at Chebyshev distance r, none nearer than r.
    for (int r = 1;; ++r) {
      if (best >= 0 && long(r) * r >= best) break;
      if (cx - r < 0 && cy - r < 0 && cx + r >= w_ && cy + r >= h_) break;
      for (int dy = -r; dy <= r; ++dy) {
        const int y = cy + dy;
        if (y < 0 || y >= h_) continue;
        const int step = (dy == -r || dy == r) ? 1 : 2 * r;
        for (int dx = -r; dx <= r; dx += step) {
          const int x = cx + dx;
          if (x < 0 || x >= w_ || occ[static_cast<size_t>(y) * w_ + x]) continue;
          const long d2 = long(dx) * dx + long(dy) * dy;
          if (best < 0 || d2 < best) best = d2;
        }
      }
    }
    depth(static_cast<size_t>(i), best < 0 ? kInf : double(best));
  }
}

double DistanceField::at_local(int fx, int fy) const {
  if (empty()) return kFar;
  fx = std::clamp(fx, 0, w_ - 1);
  fy = std::clamp(fy, 0, h_ - 1);
  return d_[static_cast<size_t>(fy) * w_ + fx];
}

double DistanceField::distance(double x, double y) const {
  if (empty()) return kFar;
  const double gx = (x - ox_) / res_ - 0.5, gy = (y - oy_) / res_ - 0.5;
  const int ix = static_cast<int>(std::floor(gx)), iy = static_cast<int>(std::floor(gy));
  const double tx = gx - ix, ty = gy - iy;
  const double a = at_local(ix, iy), b = at_local(ix + 1, iy), c = at_local(ix, iy + 1), d = at_local(ix + 1, iy + 1);
  return (1 - ty) * ((1 - tx) * a + tx * b) + ty * ((1 - tx) * c + tx * d);
}

}  // namespace dvlc::onboard
