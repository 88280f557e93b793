#pragma once
// Small 2D primitives for the simulated world: segments, polygons and the
// rectangular footprint of an object. Pure functions, no state.
// Vector operators live in `vec_ops` so that they never clash with operators
// another file may define; `using namespace dvlc::sim::vec_ops;` to use them.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

namespace vec_ops {
inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(Vec2 a, double s) { return {a.x * s, a.y * s}; }
inline Vec2 operator*(double s, Vec2 a) { return {a.x * s, a.y * s}; }
}  // namespace vec_ops

struct Segment {
  Vec2 a, b;
};

inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
double length(Vec2 v);
double distance(Vec2 a, Vec2 b);

// Closest point of segment ab to p, and the distance to it.
Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b);
double point_segment_distance(Vec2 p, Vec2 a, Vec2 b);

// True when the closed segments ab and cd share at least one point.
bool segments_intersect(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
// The crossing point of ab and cd when they cross at a single point.
std::optional<Vec2> segment_intersection(Vec2 a, Vec2 b, Vec2 c, Vec2 d);
// Smallest distance between any point of ab and any point of cd.
double segment_segment_distance(Vec2 a, Vec2 b, Vec2 c, Vec2 d);

// Ray origin + t * dir (dir need not be unit) against segment ab: smallest
// t >= 0 at which the ray meets the segment, in units of |dir|.
std::optional<double> ray_segment_hit(Vec2 origin, Vec2 dir, Vec2 a, Vec2 b);

// Polygons are vertex lists, closed implicitly (last vertex joins the first).
bool point_in_polygon(Vec2 p, std::span<const Vec2> polygon);
double polygon_signed_area(std::span<const Vec2> polygon);  // > 0 counter-clockwise
double polygon_area(std::span<const Vec2> polygon);
Vec2 polygon_centroid(std::span<const Vec2> polygon);
// 0 when p is inside, else the distance to the boundary.
double point_polygon_distance(Vec2 p, std::span<const Vec2> polygon);
// 0 when the segment touches or enters the polygon.
double segment_polygon_distance(Vec2 a, Vec2 b, std::span<const Vec2> polygon);
// 0 when the polygons overlap or touch.
double polygon_polygon_distance(std::span<const Vec2> p, std::span<const Vec2> q);

// Corners (counter-clockwise) of a size.x by size.y rectangle centred at c and
// turned by yaw radians.
std::array<Vec2, 4> rectangle_corners(Vec2 c, Vec2 size, double yaw);
std::array<Vec2, 4> object_footprint(const Object& o);

// Axis-aligned bounds.
struct Box {
  Vec2 lo, hi;
  bool contains(Vec2 p, double margin = 0) const {
    return p.x >= lo.x - margin && p.x <= hi.x + margin && p.y >= lo.y - margin && p.y <= hi.y + margin;
  }
};
Box bounds_of(std::span<const Vec2> points);

// Every straight piece of every wall polyline, in file order.
std::vector<Segment> wall_segments(const Scenario& s);
// For each segment of wall_segments(s): the index of the wall it came from.
std::vector<int> wall_segment_owners(const Scenario& s);

}  // namespace dvlc::sim
