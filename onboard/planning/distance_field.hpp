#pragma once
// Signed Euclidean distance to the occupied cells of a GridMap (exact
// two-pass distance transform, Felzenszwalb & Huttenlocher), over the whole
// map or a window of it. Positive outside obstacles (distance from a cell
// centre to the nearest occupied cell centre), negative inside them (minus the
// distance to the nearest non-occupied cell centre). Used for inflation (A*),
// clearance costs (drone planner) and obstacle checks.
#include <cstdint>
#include <vector>

#include "onboard/mapping/grid_map.hpp"

namespace dvlc::onboard {

class DistanceField {
 public:
  // Distance returned when no occupied cell exists in the field.
  static constexpr double kFar = 1e3;

  // Whole map. When unknown_is_occupied, unknown cells count as obstacles.
  void build(const GridMap& map, bool unknown_is_occupied = false);
  // Window of the map: cells [x0, x0 + w) x [y0, y0 + h), clipped to the map.
  // Obstacles outside the window are ignored.
  void build_window(const GridMap& map, CellIndex lo, int w, int h, bool unknown_is_occupied = false);

  bool empty() const { return w_ == 0 || h_ == 0; }
  int width() const { return w_; }
  int height() const { return h_; }
  CellIndex origin() const { return {x0_, y0_}; }  // map cell of field cell (0,0)
  double resolution() const { return res_; }
  bool any_obstacle() const { return any_obstacle_; }

  // Field cell (fx, fy) relative to origin(); clamped to the field.
  double at_local(int fx, int fy) const;
  // Map cell; outside the field -> the value of the nearest field cell.
  double at_cell(CellIndex c) const { return at_local(c.x - x0_, c.y - y0_); }
  // World point, bilinear between cell centres.
  double distance(double x, double y) const;
  // Raw row-major values (row = field y), for interpolators.
  const std::vector<double>& values() const { return d_; }
  // World position of field cell (0,0)'s centre.
  hal::Vec2 first_centre() const { return {ox_ + 0.5 * res_, oy_ + 0.5 * res_}; }

 private:
  void fill_depths(const std::vector<uint8_t>& occ);

  int x0_ = 0, y0_ = 0, w_ = 0, h_ = 0;
  double res_ = 0.1, ox_ = 0, oy_ = 0;  // ox_, oy_: world corner of field cell (0,0)
  bool any_obstacle_ = false;
  std::vector<double> d_;
};

// Is any occupied cell centre of the map within r of p (cells outside the map
// do not count)?
bool occupied_near(const GridMap& map, hal::Vec2 p, double r);
// Distance from p to the nearest occupied cell centre of the map, searched
// within r; r when there is none that close.
double clearance_within(const GridMap& map, hal::Vec2 p, double r);

// Squared Euclidean distance transform of a binary grid (true = feature), in
// cells squared; 1e20 where no feature exists. Exposed for tests.
std::vector<double> squared_distance_transform(const std::vector<uint8_t>& feature, int w, int h);

}  // namespace dvlc::onboard
