#pragma once
// Grounding: a bounding box from the reasoner becomes a global position. The
// LiDAR points that project into the box (the box's frustum) are cropped,
// clustered (PCL, inside the .cpp) and the nearest substantial cluster gives
// a robust depth (median range); with the box's bearing and the robot's pose
// this is the target's world position. With too few LiDAR points, a ray is
// cast through the map along the box's centre bearing instead.
#include <optional>

#include "hal/types.hpp"
#include "onboard/mapping/grid_map.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard {

struct GroundingConfig {
  int min_points = 5;
  double cluster_tolerance = 0.25;  // m
  double max_range = 15.0;
  // Clusters spanning less than this share of the widest one's width in the
  // image are occluders at the box's edge, not the object. Off (0: the
  // nearest cluster) by default: at 0.5, 30 generated buildings gave the same
  // outcomes on home and hospital and one more grounding failure on ruins.
  double min_relative_coverage = 0.0;
  // A map ray stopped nearer than this is no range: the camera sees past
  // what stands beside the robot (a door leaf at the drone's shoulder, the
  // toilet seen past its hinge, 2.1 m farther, gen hospital_56).
  double min_ray_range = 0.5;  // m
};

struct GroundingResult {
  bool ok = false;
  hal::Vec2 position;   // world
  double z = 0;         // height of the target (LiDAR path), world
  double range = 0;     // horizontal distance from the robot
  double bearing = 0;   // world bearing of the box centre
  int points = 0;       // LiDAR points used (the cluster's), or in the box when ray_fallback
  bool ray_fallback = false;
  bool height_prior = false;  // ray_fallback, the range from top_z (see ground_box)
  // ray_fallback: the map ray met the edge of an obstacle that ends at one
  // side of the box and carries on well past the other, so what the box
  // shows peeks past it and stands farther than the ray says (an
  // extinguisher beside an IV stand, a chair past a door jamb). ok is then
  // false, unless the class's typical height places it (height_prior).
  bool peeks_past_edge = false;
};

// `body` is the robot pose when the image was taken; the camera sits at
// body.z + camera.mount_height looking along body.yaw + camera.yaw_offset;
// LiDAR points are in the sensor frame at body.z + lidar_mount_height,
// rotated by body.yaw. Floor returns (world z below kFloorZ) are ignored.
// The position is along the box centre's bearing from the robot, at the
// median horizontal range of the nearest cluster of >= min_points points
// (fewer, as 1/range^2, for a frustum beyond 5 m; never fewer than 3).
constexpr double kFloorZ = 0.05;  // m

// Why a box shows only part of its object, so that grounding it would place
// the object on what hides the rest (a door frame, a wall end, the floor
// under a drone): cut off by one side of the image, left or right, top or
// bottom (a box across the whole width or height is a close-up and is
// whole), or a sliver a few pixels wide and many tall seen past the edge of
// something in front. None when the box can be grounded.
enum class PartialView { None, CutByImageSide, Sliver };
PartialView partial_view(const BoundingBox& box, int image_width, int image_height);
// What else is known about the box, where it is:
// - top_z: the typical height of the object's top above the floor, where its
//   class is known (a cup on a counter, a clock on a wall). Used only
//   without a LiDAR cluster, when the box's top edge lies at least 0.2 rad
//   below the horizon: the range at which that edge meets top_z, when nearer
//   than the map ray and the floor bound (height_prior is then set).
// - image: the camera image the box is in (of camera.width x camera.height).
//   The object's colour is the one on all four sides of its box (a box is
//   tight around what it shows) that covers most of it; a cluster whose
//   points fall on pixels of other colours is something in front of it (a
//   crate before a stretcher; a door jamb beside the drone, whose points
//   land around the edge of the box). When some cluster's points match the
//   colour (at least kColourMatchShare of them), only such clusters are
//   considered; otherwise those with at least kColourMajorityShare of them
//   on it; otherwise all are.
struct GroundingHints {
  std::optional<double> top_z;
  const hal::Image* image = nullptr;
  // The class hangs on a wall (clock, whiteboard, tv): above a ground robot's
  // LiDAR rings and map band, so the map ray says little about its range.
  bool mounted = false;
  // Where the body was when the LiDAR sweep was taken, if not where it was
  // for the image (`body`): a turning base moves 10 degrees and more between
  // the two. Points are placed in the world from this pose and projected into
  // the image from `body`.
  std::optional<hal::Pose> scan_pose;
};
constexpr double kColourMatchShare = 0.8;
constexpr double kColourMajorityShare = 0.5;
GroundingResult ground_box(const BoundingBox& box, const hal::CameraInfo& camera, const hal::Pose& body,
                           const hal::LidarScan& scan, double lidar_mount_height, const GridMap& map,
                           const GroundingConfig& cfg, const GroundingHints& hints = {});

// The camera model (the simulator renders this way). Pinhole with
//   cx = width / 2, cy = height / 2, fx = (width / 2) / tan(hfov / 2), fy = fx
// (square pixels; the vertical field of view follows from the aspect).
// Pixel column u (an index, 0..width-1; fractional values allowed) is the
// bearing relative to the camera axis
//   atan((cx - (u + 0.5)) / fx),  positive to the LEFT (counter-clockwise),
// and pixel row v the elevation atan((cy - (v + 0.5)) / fy), positive up.
// Continuous image coordinates (as in box edges) put pixel u's centre at
// u + 0.5: a box [x_min, x_max) spans [x_min, x_max] and its centre column
// is (x_min + x_max) / 2 in continuous coordinates.
double focal_length(const hal::CameraInfo& camera);
// Pixel column -> bearing relative to the camera axis (pinhole).
double pixel_bearing(const hal::CameraInfo& camera, double u);
// Pixel (u, v) -> elevation of its ray above the horizontal plane (pinhole:
// away from the centre column a row looks less steeply up or down, by the
// cosine of the pixel's bearing; 30 % at 40 degrees off the axis).
double pixel_elevation(const hal::CameraInfo& camera, double u, double v);

// A world point (z above the floor) in continuous image coordinates of a
// camera on `body`; nullopt when it is not in front of the camera (the
// result may lie outside the image).
struct ImagePoint {
  double u = 0, v = 0;
};
std::optional<ImagePoint> project_world_point(const hal::CameraInfo& camera, const hal::Pose& body, double x,
                                              double y, double z);

// First occupied cell along a horizontal ray from `from` at world bearing
// `bearing`, within max_range: the point where the ray enters that cell.
// The start cell itself is skipped; unknown cells are passed through.
std::optional<hal::Vec2> cast_map_ray(const GridMap& map, hal::Vec2 from, double bearing, double max_range);

}  // namespace dvlc::onboard
