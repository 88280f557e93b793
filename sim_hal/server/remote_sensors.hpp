#pragma once
// The sensor side of hal:: for a daemon against dvlc-world: each adapter
// holds what the simulator link delivered last (RemoteRobot feeds them).
#include <optional>

#include "hal/sensors.hpp"
#include "sim_hal/server/sim_wire.hpp"

namespace dvlc::sim {

class RemotePoseSource final : public hal::PoseSource {
 public:
  std::optional<hal::PoseStamped> latest() override { return pose_; }
  void feed(hal::Time t, const hal::Pose& p) { pose_ = hal::PoseStamped{t, p}; }

 private:
  std::optional<hal::PoseStamped> pose_;
};

// A sweep is handed out once (poll() semantics of hal::Lidar).
class RemoteLidar final : public hal::Lidar {
 public:
  RemoteLidar(double max_range, double mount_height) : max_range_(max_range), mount_height_(mount_height) {}
  std::optional<hal::LidarScan> poll() override {
    auto s = std::move(scan_);
    scan_.reset();
    return s;
  }
  double max_range() const override { return max_range_; }
  double mount_height() const override { return mount_height_; }
  void feed(LidarFrame f) {
    max_range_ = f.max_range;
    mount_height_ = f.mount_height;
    scan_ = std::move(f.scan);
    ++sweeps_;
  }
  uint64_t sweeps() const { return sweeps_; }

 private:
  double max_range_, mount_height_;
  std::optional<hal::LidarScan> scan_;
  uint64_t sweeps_ = 0;
};

// The geometry is the world's (sent with every frame), the YAML's until then.
class RemoteCamera final : public hal::Camera {
 public:
  explicit RemoteCamera(hal::CameraInfo info) : info_(std::move(info)) {}
  const hal::CameraInfo& info() const override { return info_; }
  std::optional<hal::Image> latest() override {
    if (image_.empty()) return std::nullopt;
    return image_;
  }
  void feed(CameraFrame f) {
    info_ = std::move(f.info);
    image_ = std::move(f.image);
  }

 private:
  hal::CameraInfo info_;
  hal::Image image_;
};

}  // namespace dvlc::sim
