#include "sim_hal/kinematics/collision_sweep.hpp"

#include <cmath>

namespace dvlc::sim {

SweepResult sweep_circle(const World& world, Vec2 from, Vec2 to, double radius, double z0, double z1) {
  SweepResult r;
  r.reached = from;
  const double len = std::hypot(to.x - from.x, to.y - from.y);
  if (len <= 0) return {to, false, -1};
  if (world.collides(from, radius, z0, z1)) return {to, false, -1};
  const int n = std::max(1, static_cast<int>(std::ceil(len / (radius * 0.45))));
  for (int i = 1; i <= n; ++i) {
    const double f = static_cast<double>(i) / n;
    const Vec2 p{from.x + (to.x - from.x) * f, from.y + (to.y - from.y) * f};
    if (const auto hit = world.collides(p, radius, z0, z1)) {
      r.blocked = true;
      r.prim = *hit;
      // Refine: bisect between the last free and the first blocked sub-step.
      Vec2 lo = r.reached, hi = p;
      for (int k = 0; k < 12; ++k) {
        const Vec2 mid{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2};
        if (world.collides(mid, radius, z0, z1)) hi = mid; else lo = mid;
      }
      r.reached = lo;
      return r;
    }
    r.reached = p;
  }
  return r;
}

}  // namespace dvlc::sim
