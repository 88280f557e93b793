#pragma once
// The robot's 2D map: free / occupied / unknown cells on a fixed grid in the
// world frame. Its extent is fixed for a whole trial (the operating area of
// the robot's YAML), so the mini-map drawn from it keeps one scale.
#include <cmath>
#include <cstdint>
#include <vector>

#include "hal/types.hpp"

namespace dvlc::onboard {

enum class Cell : uint8_t { Unknown = 0, Free = 1, Occupied = 2 };

struct CellIndex {
  int x = 0, y = 0;
  bool operator==(const CellIndex&) const = default;
};

struct GridSpec {
  double origin_x = 0, origin_y = 0;  // world position of cell (0,0)'s corner
  double resolution = 0.1;            // metres per cell
  int width = 400, height = 300;      // cells
};

class GridMap {
 public:
  GridMap() : GridMap(GridSpec{}) {}
  explicit GridMap(const GridSpec& spec)
      : spec_(spec), cells_(static_cast<size_t>(spec.width) * spec.height, Cell::Unknown) {}

  const GridSpec& spec() const { return spec_; }
  int width() const { return spec_.width; }
  int height() const { return spec_.height; }
  double resolution() const { return spec_.resolution; }

  bool in_bounds(CellIndex c) const { return c.x >= 0 && c.y >= 0 && c.x < spec_.width && c.y < spec_.height; }
  CellIndex to_cell(double x, double y) const {
    return {static_cast<int>(std::floor((x - spec_.origin_x) / spec_.resolution)),
            static_cast<int>(std::floor((y - spec_.origin_y) / spec_.resolution))};
  }
  hal::Vec2 to_world(CellIndex c) const {
    return {spec_.origin_x + (c.x + 0.5) * spec_.resolution, spec_.origin_y + (c.y + 0.5) * spec_.resolution};
  }
  size_t index(CellIndex c) const { return static_cast<size_t>(c.y) * spec_.width + c.x; }

  Cell at(CellIndex c) const { return in_bounds(c) ? cells_[index(c)] : Cell::Unknown; }
  Cell at_world(double x, double y) const { return at(to_cell(x, y)); }
  void set(CellIndex c, Cell v) {
    if (in_bounds(c)) cells_[index(c)] = v;
  }
  const std::vector<Cell>& cells() const { return cells_; }
  std::vector<Cell>& cells() { return cells_; }

 private:
  GridSpec spec_;
  std::vector<Cell> cells_;
};

}  // namespace dvlc::onboard
