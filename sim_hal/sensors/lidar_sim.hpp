#pragma once
// Multi-ring spinning LiDAR by ray casting: each azimuth is cast once in 2D
// and every ring is resolved against that hit list. Points are in the sensor
// frame (x forward, y left, z up; the body frame at the mount height), with
// Gaussian range noise and random dropouts from a seeded stream.
//
// A sweep is two passes: the geometry (the noise-free range of every column
// and ring, a pure function of the pose and the world's obstacles), in
// kChunks column ranges that may be prepared ahead and on several threads
// (prepare()), then the noise, drawn in column and ring order from the one
// stream (scan_into()). Geometry prepared for the same pose and the same
// obstacle map version is used as it is, so a sweep is the same whether or
// not, and on whichever threads, it was prepared. The noise pass too may be
// done ahead (prefinish()) for a sweep expected at a given time and pose:
// the stream's state before it is kept, and a sweep then asked for another
// time or pose starts again from that state, as if nothing had been drawn.
#include <cstdint>
#include <vector>

#include "hal/types.hpp"
#include "sim_hal/sensors/ray_caster.hpp"
#include "sim_hal/sensors/sensor_rng.hpp"

namespace dvlc::sim {

class World;

struct LidarParams {
  int rings = 16;
  double elevation_min_deg = -15.0;
  double elevation_max_deg = 15.0;
  int columns = 1800;  // 0.2 degree step
  double min_range = 0.1;
  double max_range = 20.0;
  double range_sigma = 0.01;  // metres
  double dropout_rate = 0.0;  // probability a return is lost
  double mount_height = 0.0;  // above the body's z
  // Door frames (lintels) are left out so that 2D projections of a scan see
  // every doorway open at every height band.
  PrimMask mask = kMaskSolid;
};

struct LidarStats {
  uint64_t scans = 0;
  uint64_t points = 0;
  uint64_t dropped = 0;
};

class LidarSim {
 public:
  LidarSim(const World& world, LidarParams params, uint64_t seed);

  static constexpr int kChunks = 4;

  // One sweep from the body pose (sensor at pose.z + mount_height).
  hal::LidarScan scan(const hal::Pose& body, hal::Time stamp);
  void scan_into(const hal::Pose& body, hal::Time stamp, hal::LidarScan& out);
  // The geometry of chunk `chunk` (0 .. kChunks - 1) of a sweep from `body`;
  // calls for distinct chunks may run at once (nothing else may).
  void prepare(const hal::Pose& body, int chunk);
  // The whole sweep scan_into(body, stamp) would return, made now (after
  // prepare(); not at once with anything else on this LidarSim).
  void prefinish(const hal::Pose& body, hal::Time stamp);

  const LidarParams& params() const { return params_; }
  const LidarStats& stats() const { return stats_; }

 private:
  // What a chunk's ranges were cast for: the pose bit for bit, and the map.
  struct GeometryKey {
    uint64_t x = 0, y = 0, z = 0, yaw = 0;
    uint64_t version = 0;
    bool valid = false;
    bool operator==(const GeometryKey&) const = default;
  };
  struct Chunk {
    explicit Chunk(const ObstacleMap& map) : caster(map) {}
    RayCaster caster;
    std::vector<RayHit> hits;
    GeometryKey key;
  };
  GeometryKey key_of(const hal::Pose& body) const;
  // The noise pass over the prepared geometry, counting into `st`.
  void render(hal::Time stamp, hal::LidarScan& out, LidarStats& st);
  // Forgets a sweep made ahead, and the draws it took.
  void drop_pending();

  const World& world_;
  LidarParams params_;
  SensorRng rng_;
  std::vector<double> tan_, sec_;       // per ring
  std::vector<double> cos_az_, sin_az_; // per column, sensor frame
  std::vector<Chunk> chunks_;
  std::vector<double> range_h_;  // noise-free horizontal range, column-major (column * rings + ring)
  LidarStats stats_;
  // A sweep made ahead (prefinish), for this pose and stamp, with the
  // stream as it was before it and the counts it adds when handed out.
  bool pending_ = false;
  GeometryKey pending_key_;
  hal::Time pending_stamp_{0};
  hal::LidarScan pending_scan_;
  LidarStats pending_stats_;
  SensorRng rng_before_;
};

}  // namespace dvlc::sim
