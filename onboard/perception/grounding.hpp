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
};

struct GroundingResult {
  bool ok = false;
  hal::Vec2 position;   // world
  double z = 0;         // height of the target (LiDAR path), world
  double range = 0;     // horizontal distance from the robot
  double bearing = 0;   // world bearing of the box centre
  int points = 0;       // LiDAR points used
  bool ray_fallback = false;
};

// `body` is the robot pose when the image was taken; the camera sits at
// body.z + camera.mount_height looking along body.yaw + camera.yaw_offset;
// LiDAR points are in the sensor frame at body.z + lidar_mount_height.
GroundingResult ground_box(const BoundingBox& box, const hal::CameraInfo& camera, const hal::Pose& body,
                           const hal::LidarScan& scan, double lidar_mount_height, const GridMap& map,
                           const GroundingConfig& cfg);

// Pixel column -> bearing relative to the camera axis (pinhole).
double pixel_bearing(const hal::CameraInfo& camera, double u);

}  // namespace dvlc::onboard
