#include "sim_hal/world/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dvlc::sim {

using namespace vec_ops;

double length(Vec2 v) { return std::hypot(v.x, v.y); }
double distance(Vec2 a, Vec2 b) { return length(a - b); }

Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  if (l2 <= 0) return a;
  const double t = std::clamp(dot(p - a, ab) / l2, 0.0, 1.0);
  return a + ab * t;
}

double point_segment_distance(Vec2 p, Vec2 a, Vec2 b) { return distance(p, closest_point_on_segment(p, a, b)); }

namespace {
int orientation(Vec2 a, Vec2 b, Vec2 c) {
  const double v = cross(b - a, c - a);
  constexpr double kEps = 1e-12;
  return v > kEps ? 1 : (v < -kEps ? -1 : 0);
}
bool on_segment(Vec2 p, Vec2 a, Vec2 b) {
  return std::min(a.x, b.x) - 1e-12 <= p.x && p.x <= std::max(a.x, b.x) + 1e-12 &&
         std::min(a.y, b.y) - 1e-12 <= p.y && p.y <= std::max(a.y, b.y) + 1e-12;
}
}  // namespace

bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && on_segment(c, a, b)) return true;
  if (o2 == 0 && on_segment(d, a, b)) return true;
  if (o3 == 0 && on_segment(a, c, d)) return true;
  if (o4 == 0 && on_segment(b, c, d)) return true;
  return false;
}

std::optional<Vec2> segment_intersection(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  const Vec2 r = b - a, s = d - c;
  const double den = cross(r, s);
  if (std::abs(den) < 1e-15) return std::nullopt;
  const double t = cross(c - a, s) / den;
  const double u = cross(c - a, r) / den;
  if (t < -1e-12 || t > 1 + 1e-12 || u < -1e-12 || u > 1 + 1e-12) return std::nullopt;
  return a + r * t;
}

double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d) {
  if (segments_intersect(a, b, c, d)) return 0;
  return std::min({point_segment_distance(a, c, d), point_segment_distance(b, c, d), point_segment_distance(c, a, b),
                   point_segment_distance(d, a, b)});
}

std::optional<double> ray_segment_hit(Vec2 o, Vec2 dir, Vec2 a, Vec2 b) {
  const Vec2 s = b - a;
  const double den = cross(dir, s);
  if (std::abs(den) < 1e-15) return std::nullopt;  // parallel: grazing hits ignored
  const double t = cross(a - o, s) / den;
  const double u = cross(a - o, dir) / den;
  if (t < 0 || u < 0 || u > 1) return std::nullopt;
  return t;
}

bool point_in_polygon(Vec2 p, std::span<const Vec2> poly) {
  bool inside = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = poly[i], b = poly[j];
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

double polygon_signed_area(std::span<const Vec2> poly) {
  double s = 0;
  const size_t n = poly.size();
  for (size_t i = 0; i < n; ++i) s += cross(poly[i], poly[(i + 1) % n]);
  return s / 2;
}

double polygon_area(std::span<const Vec2> poly) { return std::abs(polygon_signed_area(poly)); }

Vec2 polygon_centroid(std::span<const Vec2> poly) {
  const double a = polygon_signed_area(poly);
  const size_t n = poly.size();
  if (n == 0) return {};
  if (std::abs(a) < 1e-12) {
    Vec2 m{};
    for (auto p : poly) m = m + p;
    return m * (1.0 / static_cast<double>(n));
  }
  Vec2 c{};
  for (size_t i = 0; i < n; ++i) {
    const Vec2 p = poly[i], q = poly[(i + 1) % n];
    const double w = cross(p, q);
    c = c + (p + q) * w;
  }
  return c * (1.0 / (6 * a));
}

double point_polygon_distance(Vec2 p, std::span<const Vec2> poly) {
  if (poly.empty()) return std::numeric_limits<double>::infinity();
  if (poly.size() >= 3 && point_in_polygon(p, poly)) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i)
    best = std::min(best, point_segment_distance(p, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

double segment_polygon_distance(Vec2 a, Vec2 b, std::span<const Vec2> poly) {
  if (poly.empty()) return std::numeric_limits<double>::infinity();
  if (poly.size() >= 3 && (point_in_polygon(a, poly) || point_in_polygon(b, poly))) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < poly.size(); ++i)
    best = std::min(best, segment_segment_distance(a, b, poly[i], poly[(i + 1) % poly.size()]));
  return best;
}

double polygon_polygon_distance(std::span<const Vec2> p, std::span<const Vec2> q) {
  if (p.empty() || q.empty()) return std::numeric_limits<double>::infinity();
  if ((q.size() >= 3 && point_in_polygon(p[0], q)) || (p.size() >= 3 && point_in_polygon(q[0], p))) return 0;
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < p.size(); ++i)
    best = std::min(best, segment_polygon_distance(p[i], p[(i + 1) % p.size()], q));
  return best;
}

std::array<Vec2, 4> rectangle_corners(Vec2 c, Vec2 size, double yaw) {
  const double cs = std::cos(yaw), sn = std::sin(yaw);
  const double hx = size.x / 2, hy = size.y / 2;
  const auto at = [&](double u, double v) { return Vec2{c.x + u * cs - v * sn, c.y + u * sn + v * cs}; };
  return {at(-hx, -hy), at(hx, -hy), at(hx, hy), at(-hx, hy)};
}

std::array<Vec2, 4> object_footprint(const Object& o) { return rectangle_corners(o.position, o.size, o.yaw); }

Box bounds_of(std::span<const Vec2> pts) {
  Box b{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()},
        {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()}};
  for (auto p : pts) {
    b.lo.x = std::min(b.lo.x, p.x);
    b.lo.y = std::min(b.lo.y, p.y);
    b.hi.x = std::max(b.hi.x, p.x);
    b.hi.y = std::max(b.hi.y, p.y);
  }
  return b;
}

std::vector<Segment> wall_segments(const Scenario& s) {
  std::vector<Segment> out;
  for (const auto& w : s.walls) {
    if (w.points.size() == 1) out.push_back({w.points[0], w.points[0]});
    for (size_t i = 0; i + 1 < w.points.size(); ++i) out.push_back({w.points[i], w.points[i + 1]});
  }
  return out;
}

std::vector<int> wall_segment_owners(const Scenario& s) {
  std::vector<int> out;
  for (size_t k = 0; k < s.walls.size(); ++k) {
    const size_t n = s.walls[k].points.size();
    const size_t segs = n == 1 ? 1 : (n == 0 ? 0 : n - 1);
    out.insert(out.end(), segs, static_cast<int>(k));
  }
  return out;
}

}  // namespace dvlc::sim
