#pragma once
// hal::PoseSource over a simulated body: the ground-truth pose at the world's
// sim time plus optional Gaussian noise (seeded, repeatable).
#include "hal/sensors.hpp"
#include "sim_hal/sensors/sensor_rng.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

struct PoseNoise {
  double sigma_xy = 0.0;   // metres
  double sigma_z = 0.0;    // metres
  double sigma_yaw = 0.0;  // radians
};

class SimPoseSource final : public hal::PoseSource {
 public:
  SimPoseSource(const World& world, const Body& body, PoseNoise noise = {}, uint64_t seed = 1)
      : world_(world), body_(body), noise_(noise), rng_(seed) {}

  std::optional<hal::PoseStamped> latest() override {
    hal::Pose p = body_.pose();
    if (noise_.sigma_xy > 0) {
      p.x += noise_.sigma_xy * rng_.gaussian();
      p.y += noise_.sigma_xy * rng_.gaussian();
    }
    if (noise_.sigma_z > 0) p.z += noise_.sigma_z * rng_.gaussian();
    if (noise_.sigma_yaw > 0) p.yaw = std::remainder(p.yaw + noise_.sigma_yaw * rng_.gaussian(), 2 * M_PI);
    return hal::PoseStamped{world_.now(), p};
  }
  // The pose without noise (scoring, tests).
  hal::PoseStamped truth() const { return {world_.now(), body_.pose()}; }

 private:
  const World& world_;
  const Body& body_;
  PoseNoise noise_;
  SensorRng rng_;
};

}  // namespace dvlc::sim
