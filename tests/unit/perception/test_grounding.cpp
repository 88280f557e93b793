#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "hal/object_vocabulary.hpp"
#include "onboard/perception/grounding.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kLidarHeight = 0.3;

// An axis-aligned box in the world.
struct Box3 {
  double x0, x1, y0, y1, z0, z1;
};

// Ray-box intersection (slabs): the entry distance, or infinity.
double hit_box(const Box3& b, const double o[3], const double d[3]) {
  double t0 = 0, t1 = std::numeric_limits<double>::infinity();
  const double lo[3] = {b.x0, b.y0, b.z0}, hi[3] = {b.x1, b.y1, b.z1};
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < lo[k] || o[k] > hi[k]) return std::numeric_limits<double>::infinity();
      continue;
    }
    double a = (lo[k] - o[k]) / d[k], c = (hi[k] - o[k]) / d[k];
    if (a > c) std::swap(a, c);
    t0 = std::max(t0, a);
    t1 = std::min(t1, c);
  }
  return t0 <= t1 && t0 > 1e-9 ? t0 : std::numeric_limits<double>::infinity();
}

// A spinning LiDAR on `body` (rings -15..+25 degrees) in a scene of boxes
// and the floor; points in the sensor frame (x fwd, y left, z up, yawed with
// the body).
hal::LidarScan scan_scene(const hal::Pose& body, const std::vector<Box3>& scene) {
  hal::LidarScan scan;
  const double o[3] = {body.x, body.y, body.z + kLidarHeight};
  for (int ring = 0; ring <= 40; ++ring) {
    const double el = (-15.0 + ring) * kPi / 180.0;
    for (int k = 0; k < 900; ++k) {
      const double az = body.yaw + (k * 0.4 - 180.0) * kPi / 180.0;
      const double d[3] = {std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
      double t = d[2] < 0 ? -o[2] / d[2] : std::numeric_limits<double>::infinity();  // floor
      for (const auto& b : scene) t = std::min(t, hit_box(b, o, d));
      if (!std::isfinite(t) || t > 30) continue;
      const double wx = t * d[0], wy = t * d[1], wz = t * d[2];
      const double c = std::cos(body.yaw), s = std::sin(body.yaw);
      scan.points.push_back({static_cast<float>(c * wx + s * wy), static_cast<float>(-s * wx + c * wy),
                             static_cast<float>(wz)});
      scan.ring.push_back(static_cast<uint8_t>(ring));
    }
  }
  return scan;
}

// The box an object would have in the image: its 8 corners projected.
BoundingBox image_box(const hal::CameraInfo& cam, const hal::Pose& body, const Box3& b) {
  double u0 = 1e9, u1 = -1e9, v0 = 1e9, v1 = -1e9;
  for (double x : {b.x0, b.x1})
    for (double y : {b.y0, b.y1})
      for (double z : {b.z0, b.z1}) {
        const auto p = project_world_point(cam, body, x, y, z);
        EXPECT_TRUE(p.has_value());
        u0 = std::min(u0, p->u);
        u1 = std::max(u1, p->u);
        v0 = std::min(v0, p->v);
        v1 = std::max(v1, p->v);
      }
  BoundingBox box{static_cast<int>(std::floor(u0)), static_cast<int>(std::floor(v0)),
                  static_cast<int>(std::ceil(u1)), static_cast<int>(std::ceil(v1))};
  EXPECT_GE(box.x_min, 0);
  EXPECT_LE(box.x_max, cam.width);
  EXPECT_GE(box.y_min, 0);
  EXPECT_LE(box.y_max, cam.height);
  return box;
}

// A camera image of grey wall and floor; a box painted in one colour.
hal::Image grey_image(const hal::CameraInfo& cam) {
  hal::Image img;
  img.width = cam.width;
  img.height = cam.height;
  img.rgb.assign(static_cast<size_t>(img.width * img.height * 3), 120);
  return img;
}
void paint(hal::Image& img, const BoundingBox& b, hal::Rgb c) {
  for (int v = std::max(0, b.y_min); v < std::min(img.height, b.y_max); ++v)
    for (int u = std::max(0, b.x_min); u < std::min(img.width, b.x_max); ++u) {
      uint8_t* p = img.at(u, v);
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
}

// The wall x in [5.0, 5.15], a clock on it facing the robot.
const Box3 kWall{5.0, 5.15, -2.0, 8.0, 0.0, 2.5};
const Box3 kClock{4.9, 5.0, 2.6, 3.0, 1.2, 1.6};

GridMap wall_map() {
  GridMap map(GridSpec{0, 0, 0.1, 80, 60});
  for (int y = 0; y < 60; ++y)
    for (int x = 50; x <= 51; ++x) map.set({x, y}, Cell::Occupied);
  return map;
}

hal::CameraInfo camera(double yaw_offset) {
  hal::CameraInfo cam;
  cam.name = "front";
  cam.yaw_offset = yaw_offset;
  cam.hfov = kPi / 2;
  cam.width = 320;
  cam.height = 240;
  cam.mount_height = 0.5;
  return cam;
}

double dist(hal::Vec2 a, double x, double y) { return std::hypot(a.x - x, a.y - y); }

}  // namespace

TEST(CameraModel, PixelBearingAndElevation) {
  const auto cam = camera(0);
  EXPECT_NEAR(focal_length(cam), 160.0, 1e-9);
  EXPECT_NEAR(pixel_bearing(cam, 159.5), 0.0, 1e-12);  // the axis between the two centre columns
  EXPECT_GT(pixel_bearing(cam, 0), 0.0);                // left is positive
  EXPECT_NEAR(pixel_bearing(cam, -0.5), kPi / 4, 1e-12);
  EXPECT_NEAR(pixel_bearing(cam, 319.5), -kPi / 4, 1e-12);
  EXPECT_NEAR(pixel_bearing(cam, 0), std::atan(159.5 / 160.0), 1e-12);
  EXPECT_NEAR(pixel_elevation(cam, 159.5, 119.5), 0.0, 1e-12);
  EXPECT_GT(pixel_elevation(cam, 159.5, 0), 0.0);  // up is positive
  // Projection and bearing agree: a point 30 degrees left of the axis.
  const hal::Pose body{1, 2, 0, 0.4};
  const auto p = project_world_point(cam, body, 1 + 3 * std::cos(0.4 + kPi / 6), 2 + 3 * std::sin(0.4 + kPi / 6), 0.5);
  ASSERT_TRUE(p.has_value());
  EXPECT_NEAR(pixel_bearing(cam, p->u - 0.5), kPi / 6, 1e-9);
  EXPECT_NEAR(p->v, 120.0, 1e-9);
  EXPECT_FALSE(project_world_point(cam, body, 1 - 3 * std::cos(0.4), 2 - 3 * std::sin(0.4), 0.5).has_value());
  // Off the centre column a row looks less steeply down: a point 40 degrees
  // left, 3 m off and 1 m below the camera (camera height 0.5 here), its
  // elevation read back from its pixel (gen home_14: a fire extinguisher at
  // an image's edge, 7.1 m off, taken for 5.2 m off by its lower edge).
  for (const double side : {0.0, 0.7, -0.7}) {
    const auto q = project_world_point(cam, body, 1 + 3 * std::cos(0.4 + side), 2 + 3 * std::sin(0.4 + side), -0.5);
    ASSERT_TRUE(q.has_value());
    EXPECT_NEAR(pixel_elevation(cam, q->u - 0.5, q->v - 0.5), std::atan(-1.0 / 3.0), 1e-9) << side;
  }
  EXPECT_NEAR(pixel_elevation(cam, 159.5, 200.0), std::atan((120.0 - 200.5) / 160.0), 1e-12) << "the centre column's";
}

TEST(Grounding, KnownBoxOnKnownWallWithinThirtyCentimetres) {
  for (double yaw_offset : {0.0, kPi / 2, -kPi / 2}) {
    const hal::Pose body{1.0, 2.0, 0.0, 0.35 - yaw_offset};
    const auto cam = camera(yaw_offset);
    const auto scan = scan_scene(body, {kWall, kClock});
    const auto box = image_box(cam, body, kClock);
    const auto r = ground_box(box, cam, body, scan, kLidarHeight, wall_map(), GroundingConfig{});
    ASSERT_TRUE(r.ok) << yaw_offset;
    EXPECT_FALSE(r.ray_fallback);
    EXPECT_GE(r.points, 5);
    std::printf("camera %+.2f: (%.3f, %.3f) z %.2f from %d points\n", yaw_offset, r.position.x, r.position.y, r.z,
                r.points);
    EXPECT_LT(dist(r.position, 4.95, 2.8), 0.3) << r.position.x << "," << r.position.y;
    EXPECT_NEAR(r.z, 1.4, 0.3);
    EXPECT_NEAR(r.bearing, std::atan2(0.8, 3.9), 0.05);
    EXPECT_NEAR(r.range, std::hypot(3.9, 0.8), 0.3);
  }
}

// A turning base: the sweep was taken 0.6 rad before the image (0.4 s at 1.5 rad/s).
// With each sensor's own pose the crate is found by its returns; with the
// image's pose for both, they land beside its box (only a fallback is left).
TEST(Grounding, TheSweepsOwnPosePlacesItsPointsWhenTheBodyTurnedSince) {
  const hal::Pose at_image{1.0, 2.0, 0.0, 0.35};
  const hal::Pose at_sweep{1.0, 2.0, 0.0, -0.25};
  const Box3 crate{3.0, 3.4, 2.6, 3.0, 0.0, 0.8};
  const auto cam = camera(0);
  const auto scan = scan_scene(at_sweep, {crate});  // the crate alone in the hall
  const auto box = image_box(cam, at_image, crate);
  GroundingHints hints;
  hints.scan_pose = at_sweep;
  const auto r = ground_box(box, cam, at_image, scan, kLidarHeight, wall_map(), GroundingConfig{}, hints);
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.ray_fallback);
  EXPECT_LT(dist(r.position, 3.2, 2.8), 0.3) << r.position.x << "," << r.position.y;
  const auto one_pose = ground_box(box, cam, at_image, scan, kLidarHeight, wall_map(), GroundingConfig{});
  EXPECT_GE(r.points, 5);
  // One pose for both: the crate's returns are not in its box (only a
  // fallback without them, or a wrong cluster, is left).
  EXPECT_TRUE(!one_pose.ok || one_pose.ray_fallback)
      << "with one pose for both: " << one_pose.position.x << "," << one_pose.position.y << " from "
      << one_pose.points << " points";
}

TEST(Grounding, NearestClusterWinsOverTheWallBehind) {
  // A crate standing 2 m in front of the wall; its box also catches the wall
  // above it.
  const Box3 crate{3.0, 3.4, 1.0, 1.4, 0.0, 0.8};
  const hal::Pose body{0.5, 1.2, 0.0, 0.0};
  const auto cam = camera(0);
  const auto scan = scan_scene(body, {kWall, crate});
  auto box = image_box(cam, body, crate);
  box.y_min = std::max(0, box.y_min - 30);  // a loose box
  const auto r = ground_box(box, cam, body, scan, kLidarHeight, wall_map(), GroundingConfig{});
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.ray_fallback);
  EXPECT_LT(dist(r.position, 3.1, 1.2), 0.3) << r.position.x << "," << r.position.y;
}

TEST(Grounding, AnOccluderAtTheBoxEdgeIsNotTheObject) {
  // A cabinet against the wall, seen past the end of a wall that juts into
  // the left edge of its box (a door seen through a doorway beside it): the
  // nearest cluster is the wall end, a sliver of the box; the object spans it.
  const Box3 cabinet{4.6, 5.0, 0.4, 1.6, 0.0, 1.6};
  const Box3 wall_end{2.4, 2.55, 1.15, 3.0, 0.0, 2.5};
  const hal::Pose body{0.5, 0.9, 0.0, 0.0};
  const auto cam = camera(0);
  const auto scan = scan_scene(body, {kWall, cabinet, wall_end});
  const auto box = image_box(cam, body, cabinet);
  GroundingConfig spanning;
  spanning.min_relative_coverage = 0.5;
  const auto r = ground_box(box, cam, body, scan, kLidarHeight, wall_map(), spanning);
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.ray_fallback);
  EXPECT_LT(dist(r.position, 4.7, 1.0), 0.4) << r.position.x << "," << r.position.y;
  // The scene does hold the trap: the nearest cluster alone is the wall end.
  GroundingConfig nearest;
  nearest.min_relative_coverage = 0;
  const auto n = ground_box(box, cam, body, scan, kLidarHeight, wall_map(), nearest);
  ASSERT_TRUE(n.ok);
  EXPECT_LT(n.range, 2.3) << n.position.x << "," << n.position.y;
}

// A stretcher 4 m ahead of the robot, a crate before its middle; the image
// painted with the stretcher's box and the crate's over it.
struct CrateBeforeStretcher {
  hal::Pose body{0.5, 2.0, 0.0, 0.0};
  hal::CameraInfo cam = camera(0);
  Box3 stretcher{4.5, 4.9, 1.0, 3.0, 0.0, 0.9};
  Box3 crate{2.5, 2.9, 1.8, 2.2, 0.0, 0.4};
  hal::LidarScan scan = scan_scene(body, {kWall, stretcher, crate});
  BoundingBox box = image_box(cam, body, stretcher);
  BoundingBox crate_box = image_box(cam, body, crate);
  hal::Image img = grey_image(cam);
  CrateBeforeStretcher() {
    paint(img, box, {255, 200, 0});
    paint(img, crate_box, {170, 110, 0});
  }
};

// A stretcher 4 m ahead with a crate standing before its middle (seen in a
// generated hospital: the stretcher was grounded on what stood in front of
// it). The box is the stretcher's; the crate's points, the nearest cluster,
// fall on crate-coloured pixels, the stretcher's on its own colour, the one
// on all four sides of the box. Without the image the nearest cluster wins.
TEST(Grounding, AClusterOnAnotherColourThanTheBoxsObjectIsAnOccluder) {
  CrateBeforeStretcher f;
  ASSERT_GT(f.crate_box.y_min, f.box.y_min) << "the crate is lower than the stretcher: not on every side";
  const auto plain = ground_box(f.box, f.cam, f.body, f.scan, kLidarHeight, wall_map(), GroundingConfig{});
  ASSERT_TRUE(plain.ok);
  EXPECT_LT(plain.range, 2.6) << "the trap: the crate is the nearest cluster";
  const auto r = ground_box(f.box, f.cam, f.body, f.scan, kLidarHeight, wall_map(), GroundingConfig{}, GroundingHints{{}, &f.img});
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.ray_fallback);
  std::printf("colour hint: (%.2f, %.2f) range %.2f (nearest cluster: %.2f)\n", r.position.x, r.position.y, r.range,
              plain.range);
  EXPECT_LT(dist(r.position, 4.6, 2.0), 0.3) << r.position.x << "," << r.position.y;
  // An image of another size is not used.
  hal::Image small = f.img;
  small.width = f.cam.width / 2;
  EXPECT_NEAR(ground_box(f.box, f.cam, f.body, f.scan, kLidarHeight, wall_map(), GroundingConfig{}, GroundingHints{{}, &small})
                  .range,
              plain.range, 1e-9);
}

// A stretcher with a crate before it, as in the test above, but the pixels
// under a quarter of the stretcher's returns are not its colour (the edge of
// a strip a few pixels wide: gen hospital_59, 6 of 8 returns on the
// stretcher's colour, none of the hospital bed's before it). No cluster
// reaches kColourMatchShare; the one mostly on the colour is still the
// object, not the nearer crate.
TEST(Grounding, AClusterMostlyOnTheObjectsColourBeatsAnOccluderOnNone) {
  CrateBeforeStretcher f;
  const GridMap map = wall_map();
  const auto plain = ground_box(f.box, f.cam, f.body, f.scan, kLidarHeight, map, GroundingConfig{});
  ASSERT_TRUE(plain.ok);
  ASSERT_LT(plain.range, 2.6) << "the trap: the crate is the nearest cluster";
  // A quarter of the stretcher's returns onto grey pixels.
  int on = 0, total = 0;
  const double c = std::cos(f.body.yaw), s = std::sin(f.body.yaw);
  for (const auto& q : f.scan.points) {
    const double wx = f.body.x + c * q.x - s * q.y, wy = f.body.y + s * q.x + c * q.y, wz = f.body.z + kLidarHeight + q.z;
    if (wx < 4.45 || wx > 4.95 || wy < 1.0 || wy > 3.0 || wz < 0.05 || wz > 0.9) continue;  // on the stretcher
    const auto ip = project_world_point(f.cam, f.body, wx, wy, wz);
    if (!ip || ip->u < f.box.x_min || ip->u > f.box.x_max || ip->v < f.box.y_min || ip->v > f.box.y_max) continue;
    uint8_t* p = f.img.at(std::clamp(static_cast<int>(ip->u), 0, f.cam.width - 1),
                          std::clamp(static_cast<int>(ip->v), 0, f.cam.height - 1));
    if (p[0] != 255 || p[1] != 200) continue;
    if (++total % 4 == 0) p[0] = p[1] = p[2] = 120;
    else ++on;
  }
  ASSERT_GT(total, 8);
  ASSERT_LT(on, kColourMatchShare * total);
  const auto r = ground_box(f.box, f.cam, f.body, f.scan, kLidarHeight, map, GroundingConfig{}, GroundingHints{{}, &f.img});
  ASSERT_TRUE(r.ok);
  std::printf("stretcher, %d of %d returns on its colour: range %.2f (crate %.2f)\n", on, total, r.range, plain.range);
  EXPECT_LT(dist(r.position, 4.6, 2.0), 0.3) << r.position.x << "," << r.position.y;
}

// A drone beside an open door's leaf sees the object past the leaf's end:
// the map ray along the box's bearing meets the leaf 0.3 m away. That is no
// range (the toilet stood 2.1 m farther, gen hospital_56): the floor bound
// places the object instead.
TEST(Grounding, AMapRayStoppedBesideTheRobotIsNoRange) {
  const hal::Pose body{1.0, 2.8, 1.2, 0.0};
  const auto cam = camera(0);
  const Box3 bag{3.3, 3.6, 2.65, 2.95, 0.0, 0.5};
  const auto box = image_box(cam, body, bag);
  GridMap map = wall_map();
  map.set(map.to_cell(1.3, 2.8), Cell::Occupied);  // the leaf, 0.3 m ahead
  const auto r = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, map, GroundingConfig{});
  ASSERT_TRUE(r.ok);
  std::printf("map ray past a leaf beside the drone: range %.2f\n", r.range);
  EXPECT_LT(dist(r.position, 3.45, 2.8), 0.35) << r.position.x << "," << r.position.y;
  GroundingConfig near_ok;
  near_ok.min_ray_range = 0;
  EXPECT_LT(ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, map, near_ok).range, 0.5)
      << "without the rule the leaf is the range";
}

// A drone sees a bag on the floor 7.6 m ahead over the top of a chair 3.4 m
// ahead: LiDAR returns of the chair's top edge fall along the bottom rows of
// the bag's box, returns of the bag itself higher up inside it. The bag is
// the cluster seen inside the box, not the nearer one along its lower edge;
// with the bag's returns gone, that nearer one (what the bag would rest on)
// is used.
TEST(Grounding, AClusterAlongTheBoxBottomIsNotTheObjectWhenAnotherShowsAboveIt) {
  const hal::Pose body{0.0, 0.0, 1.5, 0.0};
  const auto cam = camera(0);
  const BoundingBox box{205, 141, 216, 153};
  const double camera_z = body.z + cam.mount_height;
  // The point seen at pixel (u, v) at `depth` along the camera's axis.
  auto point_at = [&](double u, double v, double depth) {
    const double f = focal_length(cam);
    const double left = depth * (0.5 * cam.width - u) / f, up = depth * (0.5 * cam.height - v) / f;
    return hal::Point3f{static_cast<float>(depth), static_cast<float>(left),
                        static_cast<float>(camera_z + up - (body.z + kLidarHeight))};
  };
  hal::LidarScan scan;
  for (double u = 206; u <= 214; u += 1.3) scan.points.push_back(point_at(u, 152.7, 3.4));   // the chair's top
  hal::LidarScan chair_only = scan;
  for (double u = 207; u <= 213; u += 1.2) scan.points.push_back(point_at(u, 146.5, 7.6));   // the bag
  const auto r = ground_box(box, cam, body, scan, kLidarHeight, GridMap(GridSpec{}), GroundingConfig{});
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.ray_fallback);
  EXPECT_NEAR(r.range, 7.6 / std::cos(r.bearing), 0.2) << "the bag, not the chair before it";
  const auto c = ground_box(box, cam, body, chair_only, kLidarHeight, GridMap(GridSpec{}), GroundingConfig{});
  ASSERT_TRUE(c.ok);
  EXPECT_FALSE(c.ray_fallback);
  EXPECT_NEAR(c.range, 3.4 / std::cos(c.bearing), 0.2) << "only the bottom cluster: it is used";
}

// A bag 7.7 m away hit by two neighbouring rings, 2 degrees apart: 0.27 m
// between the rows, more than the 0.25 m cluster tolerance. The tolerance
// grows with the range, so the eight returns are one cluster and the bag is
// grounded on them, not by a ray through the map.
TEST(Grounding, TwoRingsOnAFarObjectAreOneCluster) {
  const hal::Pose body{0.0, 0.0, 1.5, 0.0};
  const auto cam = camera(0);
  const double camera_z = body.z + cam.mount_height, f = focal_length(cam);
  const double depth = 7.7;
  hal::LidarScan scan;
  const double lidar_z = body.z + kLidarHeight;
  for (double el_deg : {-9.0, -11.0})
    for (double u = 153; u <= 167; u += 4) {
      const double left = depth * (0.5 * cam.width - u) / f;
      const double z = lidar_z + depth * std::tan(el_deg * kPi / 180.0);
      scan.points.push_back({static_cast<float>(depth), static_cast<float>(left), static_cast<float>(z - lidar_z)});
    }
  // The box around them.
  double v0 = 1e9, v1 = -1e9;
  for (const auto& p : scan.points) {
    const auto ip = project_world_point(cam, body, p.x, p.y, p.z + lidar_z);
    ASSERT_TRUE(ip.has_value());
    v0 = std::min(v0, ip->v);
    v1 = std::max(v1, ip->v);
  }
  const BoundingBox box{150, static_cast<int>(std::floor(v0)) - 2, 170, static_cast<int>(std::ceil(v1)) + 2};
  const auto r = ground_box(box, cam, body, scan, kLidarHeight, GridMap(GridSpec{}), GroundingConfig{});
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.ray_fallback) << "the LiDAR returns are used";
  EXPECT_EQ(r.points, 8);
  EXPECT_NEAR(r.range, depth, 0.1);
  (void)camera_z;
}

// Far away an object returns few points: a bag 7.55 m away gave 4 (one
// ring), the wall 0.85 m behind it 3. Beyond 5 m fewer points make a
// cluster, and the nearest one is the bag.
TEST(Grounding, AFarObjectsFewReturnsAreACluster) {
  const hal::Pose body{0.0, 0.0, 1.5, 0.0};
  const auto cam = camera(0);
  const double f = focal_length(cam), lidar_z = body.z + kLidarHeight;
  hal::LidarScan scan;
  auto add = [&](double depth, double el_deg, double u) {
    const double left = depth * (0.5 * cam.width - u) / f;
    scan.points.push_back({static_cast<float>(depth), static_cast<float>(left),
                           static_cast<float>(depth * std::tan(el_deg * kPi / 180.0))});
  };
  for (double u : {156.0, 159.0, 162.0, 165.0}) add(7.55, -9.0, u);  // the bag
  for (double u : {151.0, 153.0, 168.0}) add(8.4, -9.0, u);         // the wall behind it
  const BoundingBox box{150, 140, 170, 160};
  const auto r = ground_box(box, cam, body, scan, kLidarHeight, GridMap(GridSpec{}), GroundingConfig{});
  ASSERT_TRUE(r.ok);
  EXPECT_FALSE(r.ray_fallback);
  EXPECT_NEAR(r.range, 7.55, 0.1);
  EXPECT_EQ(r.points, 4);
  // Four returns of something 4.2 m away are too few at that range: debris
  // before a far survivor is no cluster, the survivor's returns are.
  hal::LidarScan near;
  scan = near;
  for (double u : {156.0, 159.0, 162.0, 165.0}) add(4.2, -8.0, u);
  near = scan;
  for (double u : {152.0, 155.0, 158.0, 161.0, 164.0}) add(9.0, -8.2, u);
  const auto d = ground_box(box, cam, body, near, kLidarHeight, GridMap(GridSpec{}), GroundingConfig{});
  ASSERT_TRUE(d.ok);
  EXPECT_TRUE(d.ray_fallback) << "four returns at 4.2 m are not a cluster";
  const auto s2 = ground_box(box, cam, body, scan, kLidarHeight, GridMap(GridSpec{}), GroundingConfig{});
  ASSERT_TRUE(s2.ok);
  EXPECT_FALSE(s2.ray_fallback);
  EXPECT_NEAR(s2.range, 9.0, 0.15) << "the far one's five are";
  (void)lidar_z;
}

TEST(Grounding, PartialViewsAreNotGrounded) {
  EXPECT_EQ(partial_view({100, 80, 140, 120}, 320, 240), PartialView::None);
  EXPECT_EQ(partial_view({0, 80, 40, 120}, 320, 240), PartialView::CutByImageSide);
  EXPECT_EQ(partial_view({280, 80, 319, 120}, 320, 240), PartialView::CutByImageSide);
  EXPECT_EQ(partial_view({207, 183, 215, 240}, 320, 240), PartialView::CutByImageSide) << "below the view";
  EXPECT_EQ(partial_view({100, 0, 140, 20}, 320, 240), PartialView::CutByImageSide) << "above the view";
  EXPECT_EQ(partial_view({0, 0, 320, 240}, 320, 240), PartialView::None) << "a close-up fills the view";
  EXPECT_EQ(partial_view({100, 0, 140, 240}, 320, 240), PartialView::None) << "as tall as the view";
  EXPECT_EQ(partial_view({30, 155, 32, 179}, 320, 240), PartialView::Sliver);
  EXPECT_EQ(partial_view({208, 115, 212, 146}, 320, 240), PartialView::Sliver) << "a plant's edge past a door jamb";
  EXPECT_EQ(partial_view({30, 170, 33, 174}, 320, 240), PartialView::None) << "small and far, not a sliver";
  EXPECT_EQ(partial_view({30, 150, 35, 179}, 320, 240), PartialView::None) << "narrow but wider than a sliver";
}

TEST(Grounding, TooFewPointsFallsBackToTheMapRay) {
  const hal::Pose body{1.0, 2.0, 0.0, 0.35};
  const auto cam = camera(0);
  const auto full = scan_scene(body, {kWall, kClock});
  const auto box = image_box(cam, body, kClock);
  // Keep only two of the points that land in the box.
  hal::LidarScan two;
  for (size_t i = 0; i < full.points.size() && two.points.size() < 2; ++i) {
    hal::LidarScan one;
    one.points = {full.points[i]};
    GroundingConfig cfg;
    cfg.min_points = 1;
    if (ground_box(box, cam, body, one, kLidarHeight, GridMap(GridSpec{}), cfg).points == 1)
      two.points.push_back(full.points[i]);
  }
  ASSERT_EQ(two.points.size(), 2u);
  const auto r = ground_box(box, cam, body, two, kLidarHeight, wall_map(), GroundingConfig{});
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.ray_fallback);
  EXPECT_EQ(r.points, 2);
  // Where the box centre's ray meets the wall (x = 5.0).
  const double wall_y = body.y + (5.0 - body.x) * std::tan(r.bearing);
  std::printf("ray fallback: (%.3f, %.3f) z %.2f, wall point (5.0, %.3f)\n", r.position.x, r.position.y, r.z, wall_y);
  EXPECT_LT(dist(r.position, 5.0, wall_y), 0.3) << r.position.x << "," << r.position.y;
  EXPECT_LT(dist(r.position, 4.95, 2.8), 0.3);
  EXPECT_NEAR(r.z, 1.4, 0.3);
}

// A bag on the floor 2.3 m ahead of a drone at 1.2 m: no LiDAR point lands
// in its box (all rings pass above it), and the ray through the map reaches
// the wall 4 m on. The box's lower edge, below the horizon, puts it where the
// floor is seen at that row instead.
TEST(Grounding, FloorObjectWithoutPointsIsPlacedWhereItMeetsTheFloor) {
  const hal::Pose body{1.0, 2.8, 1.2, 0.0};
  const auto cam = camera(0);
  const Box3 bag{3.3, 3.6, 2.65, 2.95, 0.0, 0.5};
  const auto box = image_box(cam, body, bag);
  const auto r = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, wall_map(), GroundingConfig{});
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.ray_fallback);
  std::printf("floor fallback: (%.3f, %.3f), range %.2f (the wall ray: 4.0)\n", r.position.x, r.position.y, r.range);
  EXPECT_LT(dist(r.position, 3.45, 2.8), 0.35) << r.position.x << "," << r.position.y;
  // Without a map it still has the floor.
  const auto f = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, GridMap(GridSpec{0, 0, 0.1, 80, 60}),
                            GroundingConfig{});
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.range, r.range, 1e-9);
}

// Seen in a generated hospital (gen hospital_2): a fire extinguisher 3.1 m
// from a drone, below its lowest ring; in its box, seven returns of what
// stood 4.65 m off (the sweep made a moment before the images, from
// elsewhere). The object cannot be farther than the floor seen at its
// box's lower edge: that cluster is not it.
TEST(Grounding, AClusterFartherThanTheFloorAtTheBoxBottomIsNotTheObject) {
  const hal::Pose body{1.0, 2.8, 1.2, 0.0};
  const auto cam = camera(0);
  const Box3 extinguisher{4.1, 4.4, 2.65, 2.95, 0.0, 0.6};
  const auto box = image_box(cam, body, extinguisher);
  // Eight returns 4.4 m out, 0.1-0.15 m above the floor: inside the box.
  hal::LidarScan scan;
  for (int k = 0; k < 8; ++k) {
    const double b = pixel_bearing(cam, box.x_min + (k % 4 + 0.5) * box.width() / 4.0);
    const double wz = 0.1 + 0.05 * (k / 4);
    scan.points.push_back({static_cast<float>(4.4 * std::cos(b)), static_cast<float>(4.4 * std::sin(b)),
                           static_cast<float>(wz - body.z - kLidarHeight)});
  }
  GroundingConfig cfg;
  cfg.min_points = 5;
  const auto r = ground_box(box, cam, body, scan, kLidarHeight, wall_map(), cfg);
  ASSERT_TRUE(r.ok);
  std::printf("floor bound: (%.3f, %.3f), range %.2f, ray fallback %d\n", r.position.x, r.position.y, r.range,
              r.ray_fallback);
  EXPECT_TRUE(r.ray_fallback) << "the 4.4 m cluster was taken";
  EXPECT_LT(dist(r.position, 4.25, 2.8), 0.4) << r.position.x << "," << r.position.y;
}

// A cup on a counter (top at 0.85 m) 1.6 m ahead of a drone at 1.3 m: no
// LiDAR return in its box, and the map ray reaches the wall 4 m on.
// With the class's typical top height the box's upper edge places it; seen
// from nearly level, the prior is not trusted (the ray stands).
TEST(Grounding, AnObjectOfKnownHeightBelowTheRingsIsPlacedByItsTopEdge) {
  const hal::Pose body{1.0, 2.8, 1.3, 0.0};
  const auto cam = camera(0);
  const Box3 cup{2.54, 2.66, 2.74, 2.86, 0.73, 0.85};
  const auto box = image_box(cam, body, cup);
  const auto plain = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, wall_map(), GroundingConfig{});
  ASSERT_TRUE(plain.ok);
  EXPECT_FALSE(plain.height_prior);
  EXPECT_GT(dist(plain.position, 2.6, 2.8), 0.9) << "without the prior: where its lower edge meets the floor";
  const auto r = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, wall_map(), GroundingConfig{}, GroundingHints{0.85});
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.ray_fallback);
  EXPECT_TRUE(r.height_prior);
  std::printf("height prior: (%.3f, %.3f) range %.2f (without: %.2f)\n", r.position.x, r.position.y, r.range, plain.range);
  EXPECT_LT(dist(r.position, 2.6, 2.8), 0.1) << r.position.x << "," << r.position.y;
  // 10 cm off in the assumed height moves it by little at this depression.
  const auto off = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, wall_map(), GroundingConfig{}, GroundingHints{0.75});
  EXPECT_TRUE(off.height_prior);
  EXPECT_LT(dist(off.position, 2.6, 2.8), 0.3);
  // Level with the camera's height band: no prior.
  const hal::Pose level{1.0, 2.8, 0.5, 0.0};
  const Box3 far_cup{3.4, 3.52, 2.74, 2.86, 0.73, 0.85};
  const auto lbox = image_box(cam, level, far_cup);
  const auto l = ground_box(lbox, cam, level, hal::LidarScan{}, kLidarHeight, wall_map(), GroundingConfig{}, GroundingHints{0.85});
  EXPECT_FALSE(l.height_prior);
  // A prior placing it beyond where its lower edge meets the floor is not taken.
  const auto low = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, wall_map(), GroundingConfig{}, GroundingHints{0.0});
  EXPECT_FALSE(low.height_prior);
  EXPECT_NEAR(low.range, plain.range, 1e-9);
}

// A clock high on the far wall, above every LiDAR ring of a ground robot; the
// map's band holds a cabinet in the line of sight below it. The map ray stops
// at the cabinet; the clock's top edge and its typical height place it on the
// wall.
TEST(Grounding, AWallMountedObjectAboveTheRingsIsPlacedByItsTopEdge) {
  const hal::Pose body{1.0, 2.8, 0.0, 0.0};
  const auto cam = camera(0);
  const Box3 clock{4.9, 5.0, 2.6, 3.0, 1.5, 1.9};
  GridMap map = wall_map();
  for (int y = 25; y <= 31; ++y)
    for (int x = 25; x <= 26; ++x) map.set({x, y}, Cell::Occupied);  // the cabinet, 2.5 m out
  const auto box = image_box(cam, body, clock);
  const auto plain = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, map, GroundingConfig{}, GroundingHints{1.9});
  ASSERT_TRUE(plain.ok);
  EXPECT_LT(plain.range, 1.8) << "without the mounted hint: the cabinet the ray meets";
  const auto r = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, map, GroundingConfig{},
                            GroundingHints{1.9, nullptr, true});
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.height_prior);
  EXPECT_LT(dist(r.position, 4.9, 2.8), 0.15) << r.position.x << "," << r.position.y;
  // 10 cm off in the assumed height: still within 0.4 m here.
  const auto off = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, map, GroundingConfig{},
                              GroundingHints{1.8, nullptr, true});
  EXPECT_LT(dist(off.position, 4.9, 2.8), 0.4);
  // Nearly level with the camera: no prior (the elevation is too shallow).
  const Box3 low_clock{4.9, 5.0, 2.6, 3.0, 0.5, 0.9};
  const auto lr = ground_box(image_box(cam, body, low_clock), cam, body, hal::LidarScan{}, kLidarHeight, map,
                             GroundingConfig{}, GroundingHints{0.9, nullptr, true});
  EXPECT_FALSE(lr.height_prior);
}

// A drone at 1.2 m sees a slice of an extinguisher (top 0.6 m, 3.6 m away)
// past the corner of a pillar the map holds: the box centre's ray grazes the
// pillar's corner cell at 1.6 m (seen in gen hospital_20: an extinguisher
// placed 1.5 m off on the IV stand beside it). The ray's range is then only a
// lower bound: without a typical height there is no position; with one, the
// top edge places it. A crate the map holds, the same size in the image as
// in the world, is where the ray meets it.
TEST(Grounding, ASlicePastAnObstaclesEdgeIsNotPlacedOnTheEdge) {
  const hal::Pose body{1.0, 2.75, 1.2, 0.0};
  const auto cam = camera(0);
  GridMap pillar = wall_map();
  for (int x = 26; x <= 29; ++x)
    for (int y = 0; y <= 27; ++y) pillar.set({x, y}, Cell::Occupied);  // x 2.6-3.0 m, up to y = 2.8 m
  const BoundingBox slice{157, 169, 163, 195};
  const auto bare = ground_box(slice, cam, body, hal::LidarScan{}, kLidarHeight, pillar, GroundingConfig{});
  EXPECT_TRUE(bare.ray_fallback);
  EXPECT_TRUE(bare.peeks_past_edge);
  EXPECT_FALSE(bare.ok) << "placed on the pillar at " << bare.position.x << "," << bare.position.y;
  const auto r = ground_box(slice, cam, body, hal::LidarScan{}, kLidarHeight, pillar, GroundingConfig{}, GroundingHints{0.6});
  ASSERT_TRUE(r.ok);
  EXPECT_TRUE(r.height_prior);
  std::printf("past the edge: (%.3f, %.3f) range %.2f (the ray: 1.6)\n", r.position.x, r.position.y, r.range);
  EXPECT_LT(dist(r.position, 4.6, 2.75), 0.35) << r.position.x << "," << r.position.y;

  GridMap crate = wall_map();
  for (int x = 26; x <= 28; ++x)
    for (int y = 26; y <= 28; ++y) crate.set({x, y}, Cell::Occupied);  // 0.3 m across, x 2.6-2.9
  const BoundingBox whole{144, 154, 176, 190};  // the crate's 0.3 m at 1.6 m: about 30 px
  const auto c = ground_box(whole, cam, body, hal::LidarScan{}, kLidarHeight, crate, GroundingConfig{});
  ASSERT_TRUE(c.ok);
  EXPECT_FALSE(c.peeks_past_edge);
  EXPECT_LT(dist(c.position, 2.6, 2.75), 0.1) << c.position.x << "," << c.position.y;
  // On a wall, nothing ends beside the box.
  const auto w = ground_box(slice, cam, body, hal::LidarScan{}, kLidarHeight, wall_map(), GroundingConfig{});
  ASSERT_TRUE(w.ok);
  EXPECT_FALSE(w.peeks_past_edge);
}

TEST(Grounding, NeitherLidarNorMapGivesNotOk) {
  const hal::Pose body{1.0, 2.0, 0.0, 0.35};
  const auto cam = camera(0);
  const auto box = image_box(cam, body, kClock);
  const auto r = ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, GridMap(GridSpec{0, 0, 0.1, 80, 60}),
                            GroundingConfig{});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.points, 0);
  // A degenerate box.
  EXPECT_FALSE(ground_box(BoundingBox{10, 10, 10, 20}, cam, body, scan_scene(body, {kWall}), kLidarHeight,
                          wall_map(), GroundingConfig{})
                   .ok);
  // The wall beyond max_range.
  GroundingConfig near_only;
  near_only.max_range = 2.0;
  EXPECT_FALSE(ground_box(box, cam, body, hal::LidarScan{}, kLidarHeight, wall_map(), near_only).ok);
}

TEST(MapRay, EntersTheFirstOccupiedCell) {
  GridMap map = wall_map();
  const auto hit = cast_map_ray(map, {1.05, 3.05}, 0.0, 10.0);
  ASSERT_TRUE(hit.has_value());
  EXPECT_NEAR(hit->x, 5.0, 1e-9);
  EXPECT_NEAR(hit->y, 3.05, 1e-9);
  EXPECT_FALSE(cast_map_ray(map, {1.05, 3.05}, kPi, 10.0).has_value());  // leaves the map
  const auto diag = cast_map_ray(map, {1.0, 1.0}, kPi / 4, 10.0);
  ASSERT_TRUE(diag.has_value());
  EXPECT_NEAR(diag->x, 5.0, 1e-9);
  EXPECT_NEAR(diag->y, 5.0, 1e-9);
  // Starting inside an occupied cell: that cell is skipped.
  const auto inside = cast_map_ray(map, {5.05, 3.0}, 0.0, 10.0);
  ASSERT_TRUE(inside.has_value());
  EXPECT_NEAR(inside->x, 5.1, 1e-9);
}
