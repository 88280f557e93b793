#pragma once
// Sensor interfaces. Each returns the newest sample it has (or nothing); the
// agent polls them from its single-threaded loop.
#include <optional>

#include "hal/types.hpp"

namespace dvlc::hal {

class PoseSource {
 public:
  virtual ~PoseSource() = default;
  virtual std::optional<PoseStamped> latest() = 0;
};

class Lidar {
 public:
  virtual ~Lidar() = default;
  // A complete sweep newer than the last one returned, or nothing.
  virtual std::optional<LidarScan> poll() = 0;
  virtual double max_range() const = 0;
  virtual double mount_height() const = 0;
};

class Camera {
 public:
  virtual ~Camera() = default;
  virtual const CameraInfo& info() const = 0;
  // The latest image; empty when the camera has not produced one.
  virtual std::optional<Image> latest() = 0;
};

}  // namespace dvlc::hal
