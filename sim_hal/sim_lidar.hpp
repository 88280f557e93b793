#pragma once
// hal::Lidar over LidarSim: a sweep is rendered on demand when poll() is
// called at or after the next sample time of the configured rate (sim time),
// from the body's pose at that moment.
#include "hal/sensors.hpp"
#include "sim_hal/sensors/lidar_sim.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::sim {

class SimLidar final : public hal::Lidar {
 public:
  SimLidar(const World& world, const Body& body, LidarParams params, uint64_t seed, double rate_hz = 10.0);

  std::optional<hal::LidarScan> poll() override;
  // When a sweep is due now: the geometry of one of its LidarSim::kChunks
  // chunks, cast ahead (distinct chunks may be prepared at once, on several
  // threads; the sweep poll() then returns is the same either way).
  void prepare(int chunk);
  // When a sweep is due now: the sweep itself, noise included, made ahead
  // (after every chunk was prepared; poll() hands it out if the body has not
  // moved, else makes it anew from the same noise stream state).
  void prefinish();
  double max_range() const override { return lidar_.params().max_range; }
  double mount_height() const override { return lidar_.params().mount_height; }
  const LidarStats& stats() const { return lidar_.stats(); }

 private:
  const World& world_;
  const Body& body_;
  LidarSim lidar_;
  hal::Duration period_;
  hal::Time next_{0};
  bool started_ = false;
};

}  // namespace dvlc::sim
