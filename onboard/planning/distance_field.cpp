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

std::vector<double> squared_distance_transform(const std::vector<uint8_t>& feature, int w, int h) {
  std::vector<double> g(static_cast<size_t>(w) * h);
  std::vector<double> col(h), colout(h), row(w), rowout(w);
  std::vector<int> v;
  std::vector<double> z;
  for (int x = 0; x < w; ++x) {
    for (int y = 0; y < h; ++y) col[y] = feature[static_cast<size_t>(y) * w + x] ? 0.0 : kInf;
    dt_1d(col.data(), h, colout.data(), v, z);
    for (int y = 0; y < h; ++y) g[static_cast<size_t>(y) * w + x] = colout[y];
  }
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
  std::vector<uint8_t> occ(d_.size()), fre(d_.size());
  for (int y = 0; y < h_; ++y)
    for (int x = 0; x < w_; ++x) {
      const Cell c = map.at({x0_ + x, y0_ + y});
      const bool o = c == Cell::Occupied || (unknown_is_occupied && c == Cell::Unknown);
      occ[static_cast<size_t>(y) * w_ + x] = o;
      fre[static_cast<size_t>(y) * w_ + x] = !o;
      any_obstacle_ = any_obstacle_ || o;
    }
  if (!any_obstacle_) return;
  const auto to_occ = squared_distance_transform(occ, w_, h_);
  const auto to_free = squared_distance_transform(fre, w_, h_);
  for (size_t i = 0; i < d_.size(); ++i) {
    if (occ[i])
      d_[i] = to_free[i] >= 0.5 * kInf ? -kFar : -std::sqrt(to_free[i]) * res_;
    else
      d_[i] = std::sqrt(to_occ[i]) * res_;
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
