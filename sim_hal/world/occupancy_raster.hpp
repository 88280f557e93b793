#pragma once
// A Scenario rasterised into a grid of clearances: for every cell centre, the
// exact distance to the nearest wall (its 0.15 m thickness included), object
// footprint and closed door, capped at max_clearance. A disc of radius r fits
// at a cell when the clearance there is at least r. Closed doors are kept
// apart, so one raster answers both "doors as they are" and "all doors open".
// Used for connectivity checks of generated buildings and for the known-map
// lower bound (shortest path for a robot of a given radius).
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

struct RasterOptions {
  double resolution = 0.1;          // metres per cell
  double max_clearance = 1.0;       // clearances are exact up to this
  bool include_objects = true;
  double ignore_objects_below = 0;  // objects lower than this are no obstacle (a drone at this altitude)
};

struct Cell {
  int i = 0, j = 0;  // column (x), row (y)
  bool operator==(const Cell&) const = default;
};

// Path lengths (metres) from one start over the cells a disc fits; +inf where
// it cannot get.
class DistanceField {
 public:
  DistanceField(int w, int h, double res, std::vector<float> d) : w_(w), h_(h), res_(res), d_(std::move(d)) {}
  double at(Cell c) const;
  double at(Vec2 p) const;
  // Smallest distance of a reached cell whose centre is within `tol` of the
  // polygon (or inside it); +inf when none.
  double nearest_to(std::span<const Vec2> polygon, double tol) const;
  double nearest_to(Vec2 p, double tol) const;
  size_t reached_count() const;

 private:
  int w_, h_;
  double res_;
  std::vector<float> d_;
};

class OccupancyRaster {
 public:
  explicit OccupancyRaster(const Scenario& s, RasterOptions opt = {});

  int width() const { return w_; }
  int height() const { return h_; }
  double resolution() const { return opt_.resolution; }
  const RasterOptions& options() const { return opt_; }
  bool in_bounds(Cell c) const { return c.i >= 0 && c.j >= 0 && c.i < w_ && c.j < h_; }
  Cell cell_of(Vec2 p) const;
  Vec2 centre(Cell c) const;

  // Distance from the cell centre to the nearest obstacle (capped).
  double clearance(Cell c, bool doors_open) const;
  // The obstacle geometry reaches into the cell.
  bool occupied(Cell c, bool doors_open) const;
  // A disc of `radius` fits at the cell centre. The radius used is at least
  // 0.71 cell so that an 8-connected step never slips through a thin wall.
  bool fits(Cell c, double radius, bool doors_open) const;

  // Length of the shortest 8-connected path (A*) between two points for a
  // disc of `radius`; a point the disc does not fit at is moved to the
  // nearest cell it fits within 0.3 m (the move counts). nullopt when there is
  // no path.
  std::optional<double> shortest_path_length(Vec2 from, Vec2 to, double radius, bool doors_open) const;
  // Dijkstra from one point to everywhere.
  DistanceField distances_from(Vec2 from, double radius, bool doors_open) const;
  // Flood fill: 0 where the disc can get from `from`, +inf elsewhere.
  DistanceField reachable_from(Vec2 from, double radius, bool doors_open) const;
  // Number of cells a disc of `radius` fits at.
  size_t free_count(double radius, bool doors_open) const;

 private:
  size_t idx(Cell c) const { return static_cast<size_t>(c.j) * w_ + c.i; }
  double effective_radius(double r) const;
  std::optional<std::pair<Cell, double>> snap(Vec2 p, double radius, bool doors_open) const;
  void stamp_segment(Vec2 a, Vec2 b, double half_thickness, std::vector<float>& grid);
  void stamp_polygon(std::span<const Vec2> poly, std::vector<float>& grid);

  RasterOptions opt_;
  int w_ = 0, h_ = 0;
  std::vector<float> fixed_;  // walls and objects
  std::vector<float> doors_;  // closed doors only
};

}  // namespace dvlc::sim
