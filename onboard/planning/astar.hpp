#pragma once
// A* on the robot's grid, with obstacles inflated by the body's radius.
// 8-connected, octile heuristic (admissible and consistent), so the path is
// optimal on the inflated grid.
#include <cstdint>
#include <optional>
#include <vector>

#include "onboard/mapping/grid_map.hpp"

namespace dvlc::onboard {

struct AstarConfig {
  double inflation_radius = 0.35;  // body radius plus margin (m)
  bool unknown_is_free = true;     // plan through unknown space (optimistic)
  double unknown_cost = 2.0;       // multiplier for steps into unknown cells
  size_t max_expansions = 400000;
};

struct GridPath {
  std::vector<hal::Vec2> points;  // world, start to goal
  double length = 0;              // metres
  double cost = 0;
};

class Astar {
 public:
  explicit Astar(const AstarConfig& cfg) : cfg_(cfg) {}
  // Returns nothing when no path exists. A goal inside an inflated obstacle is
  // moved to the nearest free cell within 1 m first; a goal the start cannot
  // reach (behind a thin wall, in a pocket) is replaced by the nearest
  // reachable cell within 1 m of it, if there is one.
  std::optional<GridPath> plan(const GridMap& map, hal::Vec2 from, hal::Vec2 to);
  size_t last_expansions() const { return expansions_; }
  // shortcut_path(map, path, inflation_radius) for a path on the map of the
  // last plan(): on the grid that plan() inflated when it is the same one
  // (unknown_is_free), instead of inflating the map again.
  std::vector<hal::Vec2> shortcut(const GridMap& map, const std::vector<hal::Vec2>& path) const;

 private:
  AstarConfig cfg_;
  size_t expansions_ = 0;
  std::vector<uint8_t> inflated_;  // reused between calls
  std::vector<double> g_;          // search scratch, reused
  std::vector<int32_t> parent_;
  std::vector<uint8_t> closed_;
  std::vector<int32_t> heap_pos_;  // open list slots
};

// Cell classes of an inflated grid (row-major, like GridMap::cells()).
constexpr uint8_t kInflatedFree = 0, kInflatedUnknown = 1, kInflatedBlocked = 2;

// Cells whose centre is within `radius` of an occupied cell centre, and
// occupied cells, are blocked; unknown cells are kInflatedUnknown when
// unknown_is_free, else blocked.
void inflate_grid(const GridMap& map, double radius, bool unknown_is_free, std::vector<uint8_t>& out);
// Every cell along the segment a-b (sampled at half a cell) is in the map
// and not blocked on `grid` (from inflate_grid).
bool segment_clear(const GridMap& map, const std::vector<uint8_t>& grid, hal::Vec2 a, hal::Vec2 b);

// Removes intermediate points that are in line of sight of each other on the
// inflated grid.
std::vector<hal::Vec2> shortcut_path(const GridMap& map, const std::vector<hal::Vec2>& path, double radius);
// The same on a grid inflate_grid made with unknown_is_free.
std::vector<hal::Vec2> shortcut_path(const GridMap& map, const std::vector<uint8_t>& inflated,
                                     const std::vector<hal::Vec2>& path);

}  // namespace dvlc::onboard
