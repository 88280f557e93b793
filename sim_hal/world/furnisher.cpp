#include "sim_hal/world/furnisher.hpp"

#include <cmath>
#include <limits>

namespace dvlc::sim {

namespace {
constexpr double kHalfWall = kWallThickness / 2;
constexpr double kDoorwayClearance = 0.9;
constexpr double kHalfPi = 1.5707963267948966;
}  // namespace

void Furnisher::refresh() { walls_ = wall_segments(s_); }

std::string Furnisher::fresh_name(const std::string& base) const {
  if (!s_.find_object(base)) return base;
  for (int k = 2;; ++k) {
    const std::string n = base + "_" + std::to_string(k);
    if (!s_.find_object(n)) return n;
  }
}

bool Furnisher::fits(const std::array<Vec2, 4>& fp, double wall_gap, double object_gap) const {
  for (auto p : fp)
    if (p.x < 0 || p.y < 0 || p.x > s_.size.x || p.y > s_.size.y) return false;
  const Box b = bounds_of(fp);
  // Cheap box tests first; the exact distance only for what is near.
  const auto near = [&](Vec2 a, Vec2 c, double m) {
    return std::max(a.x, c.x) >= b.lo.x - m && std::min(a.x, c.x) <= b.hi.x + m && std::max(a.y, c.y) >= b.lo.y - m &&
           std::min(a.y, c.y) <= b.hi.y + m;
  };
  for (const auto& w : walls_)
    if (near(w.a, w.b, kHalfWall + wall_gap) && segment_polygon_distance(w.a, w.b, fp) < kHalfWall + wall_gap) return false;
  for (const auto& d : s_.doors)
    if (near(d.a, d.b, kDoorwayClearance) && segment_polygon_distance(d.a, d.b, fp) < kDoorwayClearance) return false;
  for (const auto& k : keep_)
    if (near(k.c, k.c, k.r) && point_polygon_distance(k.c, fp) < k.r) return false;
  for (const auto& o : s_.objects) {
    const double r = 0.5 * std::hypot(o.size.x, o.size.y);
    if (!near(o.position, o.position, r + object_gap)) continue;
    if (polygon_polygon_distance(object_footprint(o), fp) < object_gap) return false;
  }
  return true;
}

std::optional<size_t> Furnisher::add(const std::string& name, const ObjectSpec& spec, Vec2 p, Vec2 size, double yaw) {
  Object o;
  o.name = name.empty() ? fresh_name(spec.cls) : name;
  o.cls = spec.cls;
  o.position = {snap_to(p.x, 0.01), snap_to(p.y, 0.01)};
  o.size = {snap_to(size.x, 0.01), snap_to(size.y, 0.01)};
  o.height = snap_to(spec.height, 0.01);
  o.yaw = std::round(yaw * 1000) / 1000;
  s_.objects.push_back(o);
  return s_.objects.size() - 1;
}

std::optional<size_t> Furnisher::against_wall(const RectRoom& r, const ObjectSpec& spec, int side,
                                              const std::string& name, int tries) {
  const double gap = 0.03, inset = kHalfWall + gap;
  for (int t = 0; t < tries; ++t) {
    const int sd = side >= 0 ? side : rng_.uniform_int(0, 3);
    const bool horizontal = sd == 0 || sd == 2;
    const double span_lo = (horizontal ? r.x0 : r.y0) + inset + spec.w / 2;
    const double span_hi = (horizontal ? r.x1 : r.y1) - inset - spec.w / 2;
    if (span_hi <= span_lo) continue;
    const double along = snap_to(rng_.uniform(span_lo, span_hi), 0.05);
    Vec2 p, size, back, tangent;
    switch (sd) {
      case 0: p = {along, r.y0 + inset + spec.d / 2}, size = {spec.w, spec.d}, back = {along, r.y0}, tangent = {1, 0}; break;
      case 2: p = {along, r.y1 - inset - spec.d / 2}, size = {spec.w, spec.d}, back = {along, r.y1}, tangent = {1, 0}; break;
      case 1: p = {r.x1 - inset - spec.d / 2, along}, size = {spec.d, spec.w}, back = {r.x1, along}, tangent = {0, 1}; break;
      default: p = {r.x0 + inset + spec.d / 2, along}, size = {spec.d, spec.w}, back = {r.x0, along}, tangent = {0, 1}; break;
    }
    // A real wall behind the whole object.
    bool backed = true;
    for (double u : {-spec.w / 2, 0.0, spec.w / 2}) {
      const Vec2 q{back.x + tangent.x * u, back.y + tangent.y * u};
      bool on_wall = false;
      for (const auto& w : walls_)
        if (std::min(w.a.x, w.b.x) - 0.02 <= q.x && q.x <= std::max(w.a.x, w.b.x) + 0.02 &&
            std::min(w.a.y, w.b.y) - 0.02 <= q.y && q.y <= std::max(w.a.y, w.b.y) + 0.02 &&
            point_segment_distance(q, w.a, w.b) < 0.02) {
          on_wall = true;
          break;
        }
      backed = backed && on_wall;
    }
    if (!backed) continue;
    const auto fp = rectangle_corners(p, size, 0);
    if (!fits(fp, gap - 0.01, 0.15)) continue;
    return add(name, spec, p, size, 0);
  }
  return std::nullopt;
}

std::optional<size_t> Furnisher::free_standing(const RectRoom& r, const ObjectSpec& spec, double margin,
                                               const std::string& name, int tries, std::optional<double> yaw) {
  for (int t = 0; t < tries; ++t) {
    const double a = yaw ? *yaw : kHalfPi * rng_.uniform_int(0, 1);
    const bool turned = std::abs(std::sin(a)) > 0.7;
    const double ex = turned ? spec.d : spec.w, ey = turned ? spec.w : spec.d;
    const double lo_x = r.x0 + kHalfWall + margin + ex / 2, hi_x = r.x1 - kHalfWall - margin - ex / 2;
    const double lo_y = r.y0 + kHalfWall + margin + ey / 2, hi_y = r.y1 - kHalfWall - margin - ey / 2;
    if (hi_x <= lo_x || hi_y <= lo_y) continue;
    const Vec2 p{snap_to(rng_.uniform(lo_x, hi_x), 0.05), snap_to(rng_.uniform(lo_y, hi_y), 0.05)};
    // Axis-aligned footprints are written with yaw 0 and swapped extents.
    const Vec2 size = yaw ? Vec2{spec.w, spec.d} : Vec2{ex, ey};
    const double out_yaw = yaw ? *yaw : 0;
    const auto fp = rectangle_corners(p, size, out_yaw);
    if (!fits(fp, margin, 0.4)) continue;
    return add(name, spec, p, size, out_yaw);
  }
  return std::nullopt;
}

std::optional<size_t> Furnisher::at(Vec2 p, double yaw, const ObjectSpec& spec, const std::string& name,
                                    double object_gap) {
  const auto fp = rectangle_corners(p, {spec.w, spec.d}, yaw);
  if (!fits(fp, 0.05, object_gap)) return std::nullopt;
  return add(name, spec, p, {spec.w, spec.d}, yaw);
}

std::optional<size_t> Furnisher::in_region(const Box& box, const ObjectSpec& spec, double wall_gap, double object_gap,
                                           const std::string& name, int tries, bool random_yaw) {
  for (int t = 0; t < tries; ++t) {
    const Vec2 p{snap_to(rng_.uniform(box.lo.x, box.hi.x), 0.01), snap_to(rng_.uniform(box.lo.y, box.hi.y), 0.01)};
    const double yaw = random_yaw ? std::round(rng_.uniform(0, 3.14159) * 100) / 100 : 0;
    const auto fp = rectangle_corners(p, {spec.w, spec.d}, yaw);
    if (!fits(fp, wall_gap, object_gap)) continue;
    return add(name, spec, p, {spec.w, spec.d}, yaw);
  }
  return std::nullopt;
}

}  // namespace dvlc::sim
