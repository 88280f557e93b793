#pragma once
// Small geometric and sensor value types shared by every layer.
#include <cstdint>
#include <string>
#include <vector>

#include "hal/clock.hpp"

namespace dvlc::hal {

struct Vec2 {
  double x = 0, y = 0;
};

// World-frame pose of a body: position in metres (z is height above the
// floor), yaw in radians counter-clockwise from +x.
struct Pose {
  double x = 0, y = 0, z = 0, yaw = 0;
};

struct PoseStamped {
  Time stamp{0};
  Pose pose;
};

struct Point3f {
  float x = 0, y = 0, z = 0;
};

// One LiDAR sweep in the sensor frame (x forward, y left, z up; the sensor
// frame is the body frame translated to the sensor's mount point).
struct LidarScan {
  Time stamp{0};
  std::vector<Point3f> points;
  std::vector<uint8_t> ring;  // ring index per point, same length as points
};

// An RGB image, 8 bits per channel, row-major, tightly packed.
struct Image {
  Time stamp{0};
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // width * height * 3
  bool empty() const { return width == 0 || height == 0 || rgb.empty(); }
  const uint8_t* at(int u, int v) const { return rgb.data() + 3 * (static_cast<size_t>(v) * width + u); }
  uint8_t* at(int u, int v) { return rgb.data() + 3 * (static_cast<size_t>(v) * width + u); }
};

// Pinhole camera mounted on the body: yaw offset from the body's heading,
// horizontal field of view, image size. Vertical FOV follows from the aspect.
struct CameraInfo {
  std::string name;        // front, left, back, right
  double yaw_offset = 0;   // radians
  double hfov = 1.5707963267948966;
  int width = 320;
  int height = 240;
  double mount_height = 0;  // metres above the body origin
};

}  // namespace dvlc::hal
