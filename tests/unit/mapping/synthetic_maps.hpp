#pragma once
// Hand-made grids and scans for the mapping tests and benchmarks.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "hal/types.hpp"
#include "onboard/mapping/grid_map.hpp"

namespace dvlc::onboard::testing {

inline GridMap make_grid(double w_m, double h_m, double res = 0.1) {
  GridSpec s;
  s.resolution = res;
  s.width = static_cast<int>(std::lround(w_m / res));
  s.height = static_cast<int>(std::lround(h_m / res));
  return GridMap(s);
}

// Cells whose centres lie in [x0,x1] x [y0,y1] (metres) take value v.
inline void fill_world(GridMap& g, double x0, double y0, double x1, double y1, Cell v) {
  for (int y = 0; y < g.height(); ++y)
    for (int x = 0; x < g.width(); ++x) {
      const hal::Vec2 p = g.to_world({x, y});
      if (p.x >= x0 && p.x <= x1 && p.y >= y0 && p.y <= y1) g.set({x, y}, v);
    }
}

constexpr double kWallHalf = 0.075;  // 0.15 m walls

inline void wall_v(GridMap& g, double x, double y0, double y1) {
  fill_world(g, x - kWallHalf, y0 - kWallHalf, x + kWallHalf, y1 + kWallHalf, Cell::Occupied);
}
inline void wall_h(GridMap& g, double y, double x0, double x1) {
  fill_world(g, x0 - kWallHalf, y - kWallHalf, x1 + kWallHalf, y + kWallHalf, Cell::Occupied);
}

// An explored closed room [x0,x1] x [y0,y1]: free inside, walls on the lines.
inline void closed_room(GridMap& g, double x0, double y0, double x1, double y1) {
  fill_world(g, x0, y0, x1, y1, Cell::Free);
  wall_h(g, y0, x0, x1);
  wall_h(g, y1, x0, x1);
  wall_v(g, x0, y0, y1);
  wall_v(g, x1, y0, y1);
}

// Opens a doorway in a vertical wall at x between y0 and y1.
inline void door_v(GridMap& g, double x, double y0, double y1) {
  fill_world(g, x - 0.1, y0, x + 0.1, y1, Cell::Free);
}
inline void door_h(GridMap& g, double y, double x0, double x1) {
  fill_world(g, x0, y - 0.1, x1, y + 0.1, Cell::Free);
}

// The ground truth of a 24 x 16 m house: four 8 x 8 m corner rooms and a
// central 8 x 16 m hall, 1 m doors.
inline GridMap house_truth(double res = 0.1) {
  GridMap g = make_grid(24, 16, res);
  fill_world(g, 0, 0, 24, 16, Cell::Free);
  wall_h(g, 0.1, 0.1, 23.9);
  wall_h(g, 15.9, 0.1, 23.9);
  wall_v(g, 0.1, 0.1, 15.9);
  wall_v(g, 23.9, 0.1, 15.9);
  wall_v(g, 8, 0, 16);
  wall_v(g, 16, 0, 16);
  wall_h(g, 8, 0, 8);
  wall_h(g, 8, 16, 24);
  door_v(g, 8, 3, 4);
  door_v(g, 8, 11, 12);
  door_v(g, 16, 6, 7);
  door_v(g, 16, 12, 13);
  door_h(g, 8, 3, 4);
  door_h(g, 8, 19, 20);
  return g;
}

// The house as a robot knows it part-way through: everything east of
// x = 16.4 m is still unknown.
inline GridMap house_partial(double res = 0.1) {
  GridMap g = house_truth(res);
  fill_world(g, 16.4, 0, 24, 16, Cell::Unknown);
  return g;
}

// A ring LiDAR in `truth`: rings from -15 to +15 degrees, `az` azimuths;
// walls are full height, floor at z = 0, ceiling at `ceiling`.
inline hal::LidarScan ring_scan(const GridMap& truth, const hal::Pose& s, int rings = 16, int az = 1800,
                                double max_r = 30.0, double ceiling = 2.5) {
  hal::LidarScan scan;
  scan.points.reserve(static_cast<size_t>(rings) * az);
  const double step = truth.resolution() * 0.5;
  for (int a = 0; a < az; ++a) {
    const double th = 2 * std::numbers::pi * a / az;  // sensor frame
    const double wc = std::cos(th + s.yaw), ws = std::sin(th + s.yaw);
    double d_wall = max_r + 1;
    for (double r = 0; r <= max_r; r += step) {
      const CellIndex c = truth.to_cell(s.x + r * wc, s.y + r * ws);
      if (!truth.in_bounds(c)) break;
      if (truth.at(c) == Cell::Occupied) {
        d_wall = r;
        break;
      }
    }
    for (int k = 0; k < rings; ++k) {
      const double e = (-15.0 + 30.0 * k / std::max(1, rings - 1)) * std::numbers::pi / 180.0;
      double d = d_wall;  // horizontal distance
      if (e < -1e-6) d = std::min(d, s.z / std::tan(-e));
      if (e > 1e-6) d = std::min(d, (ceiling - s.z) / std::tan(e));
      if (d > max_r) continue;  // no return
      const float px = static_cast<float>(d * std::cos(th)), py = static_cast<float>(d * std::sin(th));
      scan.points.push_back({px, py, static_cast<float>(d * std::tan(e))});
      scan.ring.push_back(static_cast<uint8_t>(k));
    }
  }
  return scan;
}

}  // namespace dvlc::onboard::testing
