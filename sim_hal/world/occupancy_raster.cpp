#include "sim_hal/world/occupancy_raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "sim_hal/world/geometry.hpp"
#include "sim_hal/world/scenario_validator.hpp"

namespace dvlc::sim {

namespace {
constexpr float kInf = std::numeric_limits<float>::infinity();
constexpr double kSqrt2 = 1.4142135623730951;
constexpr int kDi[8] = {1, -1, 0, 0, 1, 1, -1, -1};
constexpr int kDj[8] = {0, 0, 1, -1, 1, -1, 1, -1};
}  // namespace

// ---- DistanceField ----

double DistanceField::at(Cell c) const {
  if (c.i < 0 || c.j < 0 || c.i >= w_ || c.j >= h_) return kInf;
  return d_[static_cast<size_t>(c.j) * w_ + c.i];
}

double DistanceField::at(Vec2 p) const {
  return at(Cell{static_cast<int>(std::floor(p.x / res_)), static_cast<int>(std::floor(p.y / res_))});
}

double DistanceField::nearest_to(std::span<const Vec2> poly, double tol) const {
  const Box b = bounds_of(poly);
  const int i0 = std::max(0, static_cast<int>(std::floor((b.lo.x - tol) / res_)));
  const int j0 = std::max(0, static_cast<int>(std::floor((b.lo.y - tol) / res_)));
  const int i1 = std::min(w_ - 1, static_cast<int>(std::floor((b.hi.x + tol) / res_)));
  const int j1 = std::min(h_ - 1, static_cast<int>(std::floor((b.hi.y + tol) / res_)));
  double best = kInf;
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const float d = d_[static_cast<size_t>(j) * w_ + i];
      if (d >= best) continue;
      const Vec2 c{(i + 0.5) * res_, (j + 0.5) * res_};
      const double gap = poly.size() == 1 ? distance(c, poly[0]) : point_polygon_distance(c, poly);
      if (gap <= tol) best = d;
    }
  return best;
}

double DistanceField::nearest_to(Vec2 p, double tol) const { return nearest_to(std::span<const Vec2>(&p, 1), tol); }

size_t DistanceField::reached_count() const {
  return static_cast<size_t>(std::count_if(d_.begin(), d_.end(), [](float d) { return d < kInf; }));
}

// ---- OccupancyRaster ----

OccupancyRaster::OccupancyRaster(const Scenario& s, RasterOptions opt) : opt_(opt) {
  opt_.resolution = std::max(opt_.resolution, 0.01);
  w_ = std::max(1, static_cast<int>(std::ceil(s.size.x / opt_.resolution - 1e-9)));
  h_ = std::max(1, static_cast<int>(std::ceil(s.size.y / opt_.resolution - 1e-9)));
  const float cap = static_cast<float>(opt_.max_clearance);
  fixed_.assign(static_cast<size_t>(w_) * h_, cap);
  doors_.assign(static_cast<size_t>(w_) * h_, cap);
  for (const auto& seg : wall_segments(s)) stamp_segment(seg.a, seg.b, kWallThickness / 2, fixed_);
  if (opt_.include_objects)
    for (const auto& o : s.objects)
      if (o.height >= opt_.ignore_objects_below) {
        const auto fp = object_footprint(o);
        stamp_polygon(fp, fixed_);
      }
  for (const auto& d : s.doors)
    if (d.state == DoorState::Closed) stamp_segment(d.a, d.b, kDoorHalfThickness, doors_);
}

void OccupancyRaster::stamp_segment(Vec2 a, Vec2 b, double half, std::vector<float>& grid) {
  const double reach = half + opt_.max_clearance, r = opt_.resolution;
  const int i0 = std::max(0, static_cast<int>(std::floor((std::min(a.x, b.x) - reach) / r)));
  const int j0 = std::max(0, static_cast<int>(std::floor((std::min(a.y, b.y) - reach) / r)));
  const int i1 = std::min(w_ - 1, static_cast<int>(std::floor((std::max(a.x, b.x) + reach) / r)));
  const int j1 = std::min(h_ - 1, static_cast<int>(std::floor((std::max(a.y, b.y) + reach) / r)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      float& g = grid[static_cast<size_t>(j) * w_ + i];
      const Vec2 c{(i + 0.5) * r, (j + 0.5) * r};
      const Vec2 q = closest_point_on_segment(c, a, b);
      const double dx = c.x - q.x, dy = c.y - q.y, lim = half + g;
      if (dx * dx + dy * dy >= lim * lim) continue;  // no closer than what is there
      g = static_cast<float>(std::max(0.0, std::sqrt(dx * dx + dy * dy) - half));
    }
}

void OccupancyRaster::stamp_polygon(std::span<const Vec2> poly, std::vector<float>& grid) {
  const Box bx = bounds_of(poly);
  const double reach = opt_.max_clearance, r = opt_.resolution;
  const int i0 = std::max(0, static_cast<int>(std::floor((bx.lo.x - reach) / r)));
  const int j0 = std::max(0, static_cast<int>(std::floor((bx.lo.y - reach) / r)));
  const int i1 = std::min(w_ - 1, static_cast<int>(std::floor((bx.hi.x + reach) / r)));
  const int j1 = std::min(h_ - 1, static_cast<int>(std::floor((bx.hi.y + reach) / r)));
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const double d = point_polygon_distance({(i + 0.5) * r, (j + 0.5) * r}, poly);
      float& g = grid[static_cast<size_t>(j) * w_ + i];
      g = std::min(g, static_cast<float>(d));
    }
}

Cell OccupancyRaster::cell_of(Vec2 p) const {
  return {static_cast<int>(std::floor(p.x / opt_.resolution)), static_cast<int>(std::floor(p.y / opt_.resolution))};
}

Vec2 OccupancyRaster::centre(Cell c) const { return {(c.i + 0.5) * opt_.resolution, (c.j + 0.5) * opt_.resolution}; }

double OccupancyRaster::clearance(Cell c, bool doors_open) const {
  if (!in_bounds(c)) return 0;
  const size_t k = idx(c);
  return doors_open ? fixed_[k] : std::min(fixed_[k], doors_[k]);
}

bool OccupancyRaster::occupied(Cell c, bool doors_open) const { return clearance(c, doors_open) < opt_.resolution / 2; }

double OccupancyRaster::effective_radius(double r) const {
  return std::min(std::max(r, opt_.resolution * 0.7072), opt_.max_clearance);
}

bool OccupancyRaster::fits(Cell c, double radius, bool doors_open) const {
  return clearance(c, doors_open) >= effective_radius(radius);
}

std::optional<std::pair<Cell, double>> OccupancyRaster::snap(Vec2 p, double radius, bool doors_open) const {
  const Cell c = cell_of(p);
  if (fits(c, radius, doors_open)) return std::pair{c, 0.0};
  const int reach = static_cast<int>(std::ceil(0.3 / opt_.resolution));
  std::optional<std::pair<Cell, double>> best;
  for (int dj = -reach; dj <= reach; ++dj)
    for (int di = -reach; di <= reach; ++di) {
      const Cell n{c.i + di, c.j + dj};
      if (!fits(n, radius, doors_open)) continue;
      const double d = distance(p, centre(n));
      if (d <= 0.3 + 1e-9 && (!best || d < best->second)) best = std::pair{n, d};
    }
  return best;
}

std::optional<double> OccupancyRaster::shortest_path_length(Vec2 from, Vec2 to, double radius, bool doors_open) const {
  const auto s = snap(from, radius, doors_open);
  const auto g = snap(to, radius, doors_open);
  if (!s || !g) return std::nullopt;
  const double r = opt_.resolution;
  const Cell goal = g->first;
  const auto h = [&](Cell c) {
    const double dx = std::abs(c.i - goal.i), dy = std::abs(c.j - goal.j);
    return r * (std::max(dx, dy) + (kSqrt2 - 1) * std::min(dx, dy));
  };
  std::vector<double> dist(fixed_.size(), std::numeric_limits<double>::infinity());
  struct Item {
    double f, g;
    size_t k;
    bool operator>(const Item& o) const { return f > o.f; }
  };
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[idx(s->first)] = 0;
  open.push({h(s->first), 0, idx(s->first)});
  const size_t goal_k = idx(goal);
  while (!open.empty()) {
    const Item it = open.top();
    open.pop();
    if (it.g > dist[it.k]) continue;  // stale entry
    if (it.k == goal_k) return it.g + s->second + g->second;
    const Cell c{static_cast<int>(it.k % w_), static_cast<int>(it.k / w_)};
    for (int n = 0; n < 8; ++n) {
      const Cell m{c.i + kDi[n], c.j + kDj[n]};
      if (!fits(m, radius, doors_open)) continue;
      const double nd = it.g + (n < 4 ? r : r * kSqrt2);
      const size_t mk = idx(m);
      if (nd < dist[mk]) {
        dist[mk] = nd;
        open.push({nd + h(m), nd, mk});
      }
    }
  }
  return std::nullopt;
}

DistanceField OccupancyRaster::distances_from(Vec2 from, double radius, bool doors_open) const {
  std::vector<float> dist(fixed_.size(), kInf);
  const auto s = snap(from, radius, doors_open);
  if (!s) return DistanceField(w_, h_, opt_.resolution, std::move(dist));
  const double r = opt_.resolution;
  std::vector<uint8_t> ok(fixed_.size());
  for (int j = 0; j < h_; ++j)
    for (int i = 0; i < w_; ++i) ok[idx({i, j})] = fits({i, j}, radius, doors_open);
  using Item = std::pair<float, size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[idx(s->first)] = static_cast<float>(s->second);
  open.push({dist[idx(s->first)], idx(s->first)});
  while (!open.empty()) {
    const auto [d, k] = open.top();
    open.pop();
    if (d > dist[k]) continue;
    const int ci = static_cast<int>(k % w_), cj = static_cast<int>(k / w_);
    for (int n = 0; n < 8; ++n) {
      const int mi = ci + kDi[n], mj = cj + kDj[n];
      if (mi < 0 || mj < 0 || mi >= w_ || mj >= h_) continue;
      const size_t m = static_cast<size_t>(mj) * w_ + mi;
      if (!ok[m]) continue;
      const float nd = d + static_cast<float>(n < 4 ? r : r * kSqrt2);
      if (nd < dist[m]) {
        dist[m] = nd;
        open.push({nd, m});
      }
    }
  }
  return DistanceField(w_, h_, opt_.resolution, std::move(dist));
}

DistanceField OccupancyRaster::reachable_from(Vec2 from, double radius, bool doors_open) const {
  std::vector<float> seen(fixed_.size(), kInf);
  const auto s = snap(from, radius, doors_open);
  if (!s) return DistanceField(w_, h_, opt_.resolution, std::move(seen));
  std::vector<size_t> stack{idx(s->first)};
  seen[stack.back()] = 0;
  while (!stack.empty()) {
    const size_t k = stack.back();
    stack.pop_back();
    const int ci = static_cast<int>(k % w_), cj = static_cast<int>(k / w_);
    for (int n = 0; n < 8; ++n) {
      const Cell m{ci + kDi[n], cj + kDj[n]};
      if (!in_bounds(m)) continue;
      const size_t mk = idx(m);
      if (seen[mk] == 0 || !fits(m, radius, doors_open)) continue;
      seen[mk] = 0;
      stack.push_back(mk);
    }
  }
  return DistanceField(w_, h_, opt_.resolution, std::move(seen));
}

size_t OccupancyRaster::free_count(double radius, bool doors_open) const {
  size_t n = 0;
  for (int j = 0; j < h_; ++j)
    for (int i = 0; i < w_; ++i) n += fits({i, j}, radius, doors_open);
  return n;
}

}  // namespace dvlc::sim
