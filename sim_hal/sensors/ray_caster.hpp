#pragma once
// 2D ray casting over the world's obstacle grid. A ray in the floor plane
// returns every box it passes through, ordered front to back, each with the
// horizontal distances where the ray enters and leaves it and the box's
// z-range; 3D rays at any elevation are then resolved against that list
// (LiDAR rings, camera rows), with the floor (z = 0) and the ceiling
// (z = kWallHeight) handled analytically. One RayCaster per sensor: it keeps
// scratch space and is not thread-safe.
#include <optional>
#include <vector>

#include "sim_hal/world/obstacle_map.hpp"

namespace dvlc::sim {

struct RayHit {
  float t_in = 0, t_out = 0;  // horizontal distance into / out of the box
  float z0 = 0, z1 = 0;       // the box's vertical extent
  uint32_t prim = 0;          // index into ObstacleMap::prims()
  uint8_t face = 0;           // 0: entered through a local-x face, 1: local-y
};

struct RayCasterStats {
  uint64_t rays = 0;
  uint64_t cells = 0;
  uint64_t box_tests = 0;
};

class RayCaster {
 public:
  explicit RayCaster(const ObstacleMap& map);

  // Hits of primitives of `mask` along origin + t * dir (dir unit length),
  // t <= max_range, ordered by t_in. The walk stops at the first box that
  // spans the full wall height (nothing behind it can be seen).
  void cast(Vec2 origin, Vec2 dir, double max_range, PrimMask mask, std::vector<RayHit>& out);

  // Horizontal distance at which a ray of elevation tangent `tan_el` from
  // height `h` first meets a hit of the list, the floor or the ceiling;
  // `hit_index` is -1 for floor/ceiling (or nothing within range).
  static double resolve(const std::vector<RayHit>& hits, double h, double tan_el, int* hit_index = nullptr);

  // Convenience for tests: nearest hit at height z along a horizontal ray.
  std::optional<RayHit> first_at_height(Vec2 origin, Vec2 dir, double z, double max_range, PrimMask mask);

  const RayCasterStats& stats() const { return stats_; }

 private:
  const ObstacleMap& map_;
  std::vector<uint32_t> stamp_;
  uint32_t epoch_ = 0;
  RayCasterStats stats_;
};

}  // namespace dvlc::sim
