#pragma once
// hal::Camera over CameraSim: the image is re-rendered on demand when asked
// at or after the next frame time of the configured rate (sim time); between
// frames the last image is returned. The instance-id image of the same frame
// is kept for scoring (never handed to an agent).
#include "hal/sensors.hpp"
#include "sim_hal/sensors/camera_sim.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

class SimCamera final : public hal::Camera {
 public:
  SimCamera(const World& world, const Body& body, hal::CameraInfo info, double rate_hz = 2.0);

  const hal::CameraInfo& info() const override { return info_; }
  std::optional<hal::Image> latest() override;
  // The instance ids of the latest frame (renders if none yet).
  const InstanceImage& latest_instances();
  uint64_t frames() const { return camera_.stats().frames; }

 private:
  void refresh();

  const World& world_;
  const Body& body_;
  hal::CameraInfo info_;
  CameraSim camera_;
  hal::Duration period_;
  hal::Time next_{0};
  bool have_ = false;
  hal::Image image_;
  InstanceImage ids_;
};

}  // namespace dvlc::sim
