// Grounding a bounding box: LiDAR points in the box's frustum (own
// projection), Euclidean clusters (PCL's, euclidean_clusters.hpp), median range of the nearest one
// that spans the box (not an occluder at its edge);
// a ray through the map when the box holds too few points.
#include "onboard/perception/grounding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hal/object_vocabulary.hpp"  // hal::Rgb
#include "onboard/perception/euclidean_clusters.hpp"


namespace dvlc::onboard {

namespace {
constexpr double kMinFloorElevation = 0.05;  // rad below the horizon for a floor range
// A cluster farther than the floor seen at the box's lower edge (with this
// slack for the pose of the images against the sweep's) lies behind the
// object: whatever it rests on is at most that far.
constexpr double kFloorBoundFactor = 1.2, kFloorBoundMarginM = 0.3;
// rad below (above, for a wall-mounted object) the horizon for a range from a
// typical height: 10 cm of height error is then at most 0.66 m of range.
constexpr double kMinPriorDepression = 0.15;
// The box's bottom band (rows), where a cluster is taken for an occluder or a
// support when another shows above it: this share of the box, at least this
// many pixels.
constexpr double kBottomBandFraction = 0.15, kBottomBandMinPx = 1.5;
constexpr double kRingSpreadRad = 0.045;  // cluster tolerance per metre of range (above 2 degrees between rings)
constexpr double kFullPointsRange = 5.0;  // m: min_points up to here, fewer (as 1/range^2) beyond
constexpr int kLeastClusterPoints = 3;    // never a cluster of fewer
constexpr int kImageEdgePx = 2;   // a box this close to a side is cut off by it
constexpr int kSliverPx = 4;      // a box at most this wide and (gen home_9: a plant's 4 x 31 px past a jamb)
constexpr int kSliverAspect = 4;  // this many times as tall is a sliver past an occluder

double wrap_angle(double a) { return std::atan2(std::sin(a), std::cos(a)); }

// The map ray's hit, tested for an obstacle edge beside the box. From the
// box's centre bearing outward to each side, rays at a quarter of a cell's
// angle apart (at the hit's range) follow the surface the centre ray met for
// as long as each range stays within kSurfaceJumpM of the last. The box
// peeks past an edge when that surface ends within kEdgeCells of one side
// of the box and still carries on kCarryCells (or the box's own width) past
// the other. An object the map holds (a chair, a crate) ends on both sides
// and a wall behind the box carries on past both, so neither counts.
constexpr double kSurfaceJumpM = 0.5;
constexpr double kEdgeCells = 1.5, kCarryCells = 3.0;

bool peeks_past_edge(const GridMap& map, hal::Vec2 from, double centre, double left_edge, double right_edge,
                     double hit_range, double max_range) {
  const double res = map.spec().resolution;
  const double step = 0.25 * res / hit_range;
  const double half = 0.5 * std::abs(wrap_angle(left_edge - right_edge));
  const double carry = std::max(2 * half, kCarryCells * res / hit_range);
  const double edge = kEdgeCells * res / hit_range;
  double extent[2];  // how far past the box's edge the surface carries on, left then right
  for (int side = 0; side < 2; ++side) {
    const double dir = side == 0 ? 1.0 : -1.0;  // bearings grow to the left
    double last = hit_range;
    extent[side] = carry;
    for (double a = step; a <= half + carry; a += step) {
      const auto h = cast_map_ray(map, from, centre + dir * a, max_range);
      const double range = h ? std::hypot(h->x - from.x, h->y - from.y) : std::numeric_limits<double>::infinity();
      if (std::abs(range - last) > kSurfaceJumpM) {
        extent[side] = std::max(0.0, a - half);
        break;
      }
      last = range;
    }
  }
  const double near = std::min(extent[0], extent[1]), far = std::max(extent[0], extent[1]);
  return near <= edge && far >= carry;
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  const size_t mid = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + mid, v.end());
  const double hi = v[mid];
  if (v.size() % 2) return hi;
  const double lo = *std::max_element(v.begin(), v.begin() + mid);
  return 0.5 * (lo + hi);
}

// A point in the camera frame: forward, left, up (metres).
struct CameraPoint {
  double forward = 0, left = 0, up = 0;
};

CameraPoint to_camera(const hal::CameraInfo& camera, const hal::Pose& body, double x, double y, double z) {
  const double heading = body.yaw + camera.yaw_offset;
  const double dx = x - body.x, dy = y - body.y;
  const double c = std::cos(heading), s = std::sin(heading);
  return {c * dx + s * dy, -s * dx + c * dy, z - (body.z + camera.mount_height)};
}

constexpr double kMinForward = 0.05;  // m: points closer to the image plane are not projected
constexpr int kColourTolerance = 24;  // per channel: a pixel of the box's dominant colour

// The object's colour in its box: a box is drawn tight around what it
// shows, so the object reaches all four of its sides, while what stands in
// front of it (a crate before a stretcher) or shows through a gap rarely
// does. Of the colours (5 bits per channel) on every side of the box, the
// one covering most of the box; the mean of its pixels. Nothing when no
// colour is on every side or the image does not fit.
int colour_bin(const uint8_t* p) { return (p[0] >> 3) << 10 | (p[1] >> 3) << 5 | (p[2] >> 3); }

std::optional<hal::Rgb> object_colour(const hal::Image& img, const BoundingBox& box) {
  if (img.empty()) return std::nullopt;
  const int u0 = std::max(0, box.x_min), u1 = std::min(img.width, box.x_max);
  const int v0 = std::max(0, box.y_min), v1 = std::min(img.height, box.y_max);
  if (u1 - u0 < 2 || v1 - v0 < 2) return std::nullopt;
  std::vector<uint8_t> sides(1 << 15, 0);  // bit k: seen on side k
  std::vector<int> count(1 << 15, 0);
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) {
      const int bin = colour_bin(img.at(u, v));
      ++count[static_cast<size_t>(bin)];
      uint8_t bits = 0;
      if (v <= v0 + 1) bits |= 1;
      if (v >= v1 - 2) bits |= 2;
      if (u <= u0 + 1) bits |= 4;
      if (u >= u1 - 2) bits |= 8;
      sides[static_cast<size_t>(bin)] |= bits;
    }
  int best = -1;
  for (size_t b = 0; b < count.size(); ++b)
    if (sides[b] == 15 && (best < 0 || count[b] > count[static_cast<size_t>(best)])) best = static_cast<int>(b);
  if (best < 0) return std::nullopt;
  long sum[3] = {0, 0, 0};
  int n = 0;
  for (int v = v0; v < v1; ++v)
    for (int u = u0; u < u1; ++u) {
      const uint8_t* p = img.at(u, v);
      if (colour_bin(p) != best) continue;
      for (int k = 0; k < 3; ++k) sum[k] += p[k];
      ++n;
    }
  return hal::Rgb{static_cast<uint8_t>(sum[0] / n), static_cast<uint8_t>(sum[1] / n), static_cast<uint8_t>(sum[2] / n)};
}

bool near_colour(const uint8_t* p, hal::Rgb c) {
  return std::abs(p[0] - c.r) <= kColourTolerance && std::abs(p[1] - c.g) <= kColourTolerance &&
         std::abs(p[2] - c.b) <= kColourTolerance;
}

}  // namespace

double focal_length(const hal::CameraInfo& camera) { return 0.5 * camera.width / std::tan(0.5 * camera.hfov); }

double pixel_bearing(const hal::CameraInfo& camera, double u) {
  return std::atan((0.5 * camera.width - (u + 0.5)) / focal_length(camera));
}

double pixel_elevation(const hal::CameraInfo& camera, double u, double v) {
  const double f = focal_length(camera), side = 0.5 * camera.width - (u + 0.5);
  return std::atan((0.5 * camera.height - (v + 0.5)) / std::hypot(f, side));
}

std::optional<ImagePoint> project_world_point(const hal::CameraInfo& camera, const hal::Pose& body, double x,
                                              double y, double z) {
  const CameraPoint p = to_camera(camera, body, x, y, z);
  if (p.forward < kMinForward) return std::nullopt;
  const double f = focal_length(camera);
  return ImagePoint{0.5 * camera.width - f * p.left / p.forward, 0.5 * camera.height - f * p.up / p.forward};
}

std::optional<hal::Vec2> cast_map_ray(const GridMap& map, hal::Vec2 from, double bearing, double max_range) {
  const GridSpec& g = map.spec();
  const double dx = std::cos(bearing), dy = std::sin(bearing);
  CellIndex c = map.to_cell(from.x, from.y);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  // Amanatides-Woo traversal: t is the distance along the ray.
  const int step_x = dx > 0 ? 1 : -1, step_y = dy > 0 ? 1 : -1;
  const double delta_x = dx != 0 ? g.resolution / std::abs(dx) : kInf;
  const double delta_y = dy != 0 ? g.resolution / std::abs(dy) : kInf;
  double next_x = dx != 0 ? (g.origin_x + (c.x + (dx > 0 ? 1 : 0)) * g.resolution - from.x) / dx : kInf;
  double next_y = dy != 0 ? (g.origin_y + (c.y + (dy > 0 ? 1 : 0)) * g.resolution - from.y) / dy : kInf;
  double t = 0;
  bool first = true, was_inside = false;
  while (t <= max_range) {
    if (map.in_bounds(c)) {
      if (!first && map.at(c) == Cell::Occupied) return hal::Vec2{from.x + t * dx, from.y + t * dy};
      was_inside = true;
    } else if (was_inside) {
      return std::nullopt;  // left the map (a ray starting outside may still enter it)
    }
    first = false;
    if (next_x < next_y) {
      t = next_x;
      next_x += delta_x;
      c.x += step_x;
    } else {
      t = next_y;
      next_y += delta_y;
      c.y += step_y;
    }
  }
  return std::nullopt;
}

PartialView partial_view(const BoundingBox& box, int image_width, int image_height) {
  const bool cut_left = box.x_min <= kImageEdgePx, cut_right = box.x_max >= image_width - kImageEdgePx;
  const bool cut_top = box.y_min <= kImageEdgePx, cut_bottom = box.y_max >= image_height - kImageEdgePx;
  if (cut_left != cut_right || cut_top != cut_bottom) return PartialView::CutByImageSide;
  if (box.width() <= kSliverPx && box.height() >= kSliverAspect * box.width()) return PartialView::Sliver;
  return PartialView::None;
}

GroundingResult ground_box(const BoundingBox& box, const hal::CameraInfo& camera, const hal::Pose& body,
                           const hal::LidarScan& scan, double lidar_mount_height, const GridMap& map,
                           const GroundingConfig& cfg, const GroundingHints& hints) {
  const std::optional<double>& top_z = hints.top_z;
  GroundingResult r;
  if (box.width() <= 0 || box.height() <= 0 || camera.width <= 0 || camera.height <= 0 || camera.hfov <= 0)
    return r;
  const double centre_u = 0.5 * (box.x_min + box.x_max);  // continuous coordinates
  const double centre_v = 0.5 * (box.y_min + box.y_max);
  r.bearing = wrap_angle(body.yaw + camera.yaw_offset + pixel_bearing(camera, centre_u - 0.5));
  const double elevation = pixel_elevation(camera, centre_u - 0.5, centre_v - 0.5);
  const double bottom = pixel_elevation(camera, centre_u - 0.5, box.y_max - 0.5);  // the box's lower edge
  const double camera_z = body.z + camera.mount_height;

  // The frustum: world points whose projection falls inside the box.
  std::vector<hal::Point3f> cloud;
  std::vector<double> cloud_u, cloud_v;  // image column and row of each frustum point
  const hal::Pose& sweep = hints.scan_pose ? *hints.scan_pose : body;
  const double cy = std::cos(sweep.yaw), sy = std::sin(sweep.yaw);
  const double lidar_z = sweep.z + lidar_mount_height;
  for (const auto& p : scan.points) {
    const double wx = sweep.x + cy * p.x - sy * p.y;
    const double wy = sweep.y + sy * p.x + cy * p.y;
    const double wz = lidar_z + p.z;
    if (wz < kFloorZ) continue;
    if (std::hypot(wx - body.x, wy - body.y) > cfg.max_range) continue;
    const auto ip = project_world_point(camera, body, wx, wy, wz);
    if (!ip || ip->u < box.x_min || ip->u > box.x_max || ip->v < box.y_min || ip->v > box.y_max) continue;
    cloud.push_back({static_cast<float>(wx), static_cast<float>(wy), static_cast<float>(wz)});
    cloud_u.push_back(ip->u);
    cloud_v.push_back(ip->v);
  }
  r.points = static_cast<int>(cloud.size());

  // Neighbouring rings lie farther apart the farther the object: at 7.7 m
  // the 2 degrees between a 16-ring LiDAR's rings are 0.27 m, and a bag
  // hit by two rings would fall into two clusters: the tolerance follows the
  // frustum's median range. And an object returns fewer points the farther
  // it is (as the square of the range; a bag at 7.5 m gave 4): each cluster
  // needs min_points up to 5 m and fewer beyond, by its own range (so that
  // four returns of debris at 4 m before a far survivor do not count).
  std::vector<double> frustum_ranges;
  frustum_ranges.reserve(cloud.size());
  for (const auto& q : cloud) frustum_ranges.push_back(std::hypot(q.x - body.x, q.y - body.y));
  const double tolerance = std::max(cfg.cluster_tolerance, kRingSpreadRad * median(frustum_ranges));
  const int least = std::max(1, std::min(kLeastClusterPoints, cfg.min_points));
  auto needed = [&](double range) {
    const double falloff = range > kFullPointsRange ? std::pow(kFullPointsRange / range, 2) : 1.0;
    return std::clamp(static_cast<int>(std::lround(cfg.min_points * falloff)), least, std::max(least, cfg.min_points));
  };

  if (static_cast<int>(cloud.size()) >= least) {
    struct Cluster {
      std::vector<int> indices;
    };
    std::vector<Cluster> clusters;
    std::vector<double> cluster_range;  // median horizontal range of each kept cluster
    // An object stands on something at most as far as the floor seen at
    // its box's lower edge: a fire extinguisher below a drone's lowest ring,
    // the wall behind it in its box (4.65 m for one 3.1 m away).
    const double floor_limit = bottom < -kMinFloorElevation
                                   ? kFloorBoundFactor * camera_z / std::tan(-bottom) + kFloorBoundMarginM
                                   : std::numeric_limits<double>::infinity();
    for (auto& cl : euclidean_clusters(cloud, tolerance, least)) {
      std::vector<double> ranges;
      ranges.reserve(cl.size());
      for (int i : cl) ranges.push_back(frustum_ranges[static_cast<size_t>(i)]);
      const double range = median(ranges);
      if (static_cast<int>(cl.size()) < needed(range)) continue;
      if (range > floor_limit) continue;
      clusters.push_back({std::move(cl)});
      cluster_range.push_back(range);
    }
    // How much of the box's width each cluster spans in the image. The
    // object fills its box; something in front of it that only overlaps an
    // edge (a wall end beside a doorway, a chair leg) spans a sliver. The
    // nearest of the clusters spanning at least half as much as the widest
    // one is the object (a wall behind it may span as much, but is farther).
    // A cluster seen only along the box's bottom edge is what stands in
    // front of the object's lower part (a chair's top before a bag on the
    // floor behind it) or what it rests on: when another cluster shows
    // higher up inside the box, that one is the object.
    std::vector<double> coverage(clusters.size(), 0.0), top_v(clusters.size(), 0.0);
    double widest = 0;
    for (size_t k = 0; k < clusters.size(); ++k) {
      double u0 = std::numeric_limits<double>::infinity(), u1 = -u0, v0 = u0;
      for (int i : clusters[k].indices) {
        u0 = std::min(u0, cloud_u[static_cast<size_t>(i)]);
        u1 = std::max(u1, cloud_u[static_cast<size_t>(i)]);
        v0 = std::min(v0, cloud_v[static_cast<size_t>(i)]);
      }
      coverage[k] = (u1 - u0) / box.width();
      top_v[k] = v0;
      widest = std::max(widest, coverage[k]);
    }
    // The share of each cluster's points that land on the object's colour.
    std::vector<bool> colour_ok(clusters.size(), true);
    const bool image_fits = hints.image && hints.image->width == camera.width && hints.image->height == camera.height;
    if (const auto ref = image_fits ? object_colour(*hints.image, box) : std::nullopt) {
      std::vector<double> share(clusters.size(), 0.0);
      for (size_t k = 0; k < clusters.size(); ++k) {
        int match = 0;
        for (int i : clusters[k].indices) {
          const int u = std::clamp(static_cast<int>(cloud_u[static_cast<size_t>(i)]), 0, camera.width - 1);
          const int v = std::clamp(static_cast<int>(cloud_v[static_cast<size_t>(i)]), 0, camera.height - 1);
          match += near_colour(hints.image->at(u, v), *ref);
        }
        share[k] = match / static_cast<double>(clusters[k].indices.size());
      }
      // Where no cluster reaches the share, one whose points mostly match
      // still tells the object from what stands in front of it: a strip of
      // the object a few pixels wide loses points to the pixels beside it
      // (a stretcher behind a hospital bed, 6 of its 8 points on its colour
      // and none of the bed's 22: the bed, 1.9 m nearer, was reported).
      for (const double least : {kColourMatchShare, kColourMajorityShare}) {
        bool any = false;
        for (size_t k = 0; k < clusters.size(); ++k) {
          colour_ok[k] = share[k] >= least;
          any = any || colour_ok[k];
        }
        if (any) break;
        colour_ok.assign(clusters.size(), true);
      }
    }
    const double bottom_band = box.y_max - std::max(kBottomBandMinPx, kBottomBandFraction * box.height());
    bool any_inside = false;
    for (size_t k = 0; k < clusters.size(); ++k)
      if (colour_ok[k] && coverage[k] >= cfg.min_relative_coverage * widest && top_v[k] < bottom_band) any_inside = true;
    double best_range = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < clusters.size(); ++k) {
      const auto& cl = clusters[k];
      if (!colour_ok[k] || coverage[k] < cfg.min_relative_coverage * widest) continue;
      if (any_inside && top_v[k] >= bottom_band) continue;
      const double range = cluster_range[k];
      if (range < best_range) {
        std::vector<double> heights;
        heights.reserve(cl.indices.size());
        for (int i : cl.indices) heights.push_back(cloud[static_cast<size_t>(i)].z);
        best_range = range;
        r.range = range;
        r.z = median(heights);
        r.points = static_cast<int>(cl.indices.size());
      }
    }
    if (std::isfinite(best_range)) {
      r.ok = true;
      r.position = {body.x + r.range * std::cos(r.bearing), body.y + r.range * std::sin(r.bearing)};
      return r;
    }
  }

  // Too few points (or no cluster): the map along the box centre's bearing.
  // Where the box's lower edge lies below the horizon, the object stands on
  // something at most as far as the floor seen at that row: a bag on the
  // floor below a drone's lowest LiDAR ring is that near, not at the far
  // wall the ray reaches (seen: 9.8 m for a backpack 2.3 m away).
  auto hit = cast_map_ray(map, {body.x, body.y}, r.bearing, cfg.max_range);
  if (hit && std::hypot(hit->x - body.x, hit->y - body.y) < cfg.min_ray_range) hit.reset();
  double floor_range = std::numeric_limits<double>::infinity();
  if (bottom < -kMinFloorElevation) floor_range = camera_z / std::tan(-bottom);
  const double ray_range = hit ? std::hypot(hit->x - body.x, hit->y - body.y) : floor_range;
  if (!hit && !(floor_range <= cfg.max_range)) return r;
  r.ok = true;
  r.ray_fallback = true;
  r.range = std::min(ray_range, floor_range);
  r.position = {body.x + r.range * std::cos(r.bearing), body.y + r.range * std::sin(r.bearing)};
  if (hit && ray_range <= floor_range) {
    r.position = *hit;
    const double heading = body.yaw + camera.yaw_offset;
    r.peeks_past_edge = peeks_past_edge(map, {body.x, body.y}, r.bearing,
                                        heading + pixel_bearing(camera, box.x_min),
                                        heading + pixel_bearing(camera, box.x_max - 1.0), ray_range, cfg.max_range);
  }
  // An object of a known typical height seen from above, below the LiDAR's
  // rings (a cup on a counter under a drone: 2 points in its box, and the
  // ray went on to the wall 2 m behind it): its top edge's depression gives
  // the range at which that top stands. Only where the camera looks down on
  // it steeply enough (kMinPriorDepression) and nearer than both bounds above.
  // A wall-mounted object above the camera (a clock over a ground robot's
  // rings; its map band holds a jamb or furniture below the line of sight:
  // gen home_17's clock at 1.46 m, 4.4 m away) is placed the same way by its
  // top edge's elevation, whatever the ray met.
  if (top_z && hints.mounted && *top_z > camera_z) {
    const double top = pixel_elevation(camera, centre_u - 0.5, box.y_min - 0.5);
    if (top > kMinPriorDepression) {
      const double prior_range = (*top_z - camera_z) / std::tan(top);
      if (prior_range <= cfg.max_range) {
        r.range = prior_range;
        r.height_prior = true;
        r.position = {body.x + r.range * std::cos(r.bearing), body.y + r.range * std::sin(r.bearing)};
      }
    }
  }
  if (top_z && *top_z < camera_z) {
    const double top = pixel_elevation(camera, centre_u - 0.5, box.y_min - 0.5);
    if (top < -kMinPriorDepression) {
      // Peeking past an edge, the ray's range is only a lower bound: the
      // prior then stands, nearer or farther.
      const double prior_range = (camera_z - *top_z) / std::tan(-top);
      if (prior_range < r.range || (r.peeks_past_edge && prior_range <= cfg.max_range)) {
        r.range = prior_range;
        r.height_prior = true;
        r.position = {body.x + r.range * std::cos(r.bearing), body.y + r.range * std::sin(r.bearing)};
      }
    }
  }
  if (r.peeks_past_edge && !r.height_prior) r.ok = false;
  r.z = camera_z + r.range * std::tan(elevation);
  return r;
}

}  // namespace dvlc::onboard
