#pragma once
// LiDAR scans into a 3D occupancy map (OctoMap, inside the .cpp), projected
// to the robot's 2D free / occupied / unknown grid: a column is occupied when
// it holds an occupied voxel between min_z and max_z (the body's height
// band), free when it was observed free there. Teammates' cells are fused in
// as they arrive. The delta of own observations is taken for broadcasting.
#include <memory>

#include "onboard/mapping/grid_map.hpp"
#include "onboard/team/messages.hpp"

namespace dvlc::onboard {

struct MapperConfig {
  double voxel = 0.1;       // octree resolution (m); the grid's resolution is used (they must agree)
  double max_range = 12.0;  // rays longer than this are cut (free up to it)
  double min_z = 0.15;      // obstacle band for the 2D projection (m)
  double max_z = 2.0;
  // Every point_stride-th point of a scan is inserted (1 = all), one ray per
  // endpoint voxel. Only the band between min_z and max_z is ray cast (free
  // space above and below it is not stored): all the 2D projection needs.
  int point_stride = 2;
  // Also store occupied endpoints above and below the band (floor, ceiling)
  // in the octree. Off by default: nothing onboard reads them and they cost
  // an octree descent each per scan.
  bool map_outside_band = false;
};

struct MapperStats {
  uint64_t scans = 0;
  uint64_t points = 0;          // points inserted (after the stride)
  uint64_t voxel_updates = 0;   // octree node updates
  uint64_t cells_changed = 0;   // own 2D cells whose value changed
  uint64_t cells_fused = 0;     // teammates' cells received
};

class OccupancyMapper {
 public:
  OccupancyMapper(const GridSpec& grid, const MapperConfig& cfg);
  ~OccupancyMapper();
  OccupancyMapper(const OccupancyMapper&) = delete;
  OccupancyMapper& operator=(const OccupancyMapper&) = delete;

  // Points in the sensor frame; sensor_pose in the world frame (z = height).
  void insert_scan(const hal::LidarScan& scan, const hal::Pose& sensor_pose);
  // Teammates' cells: free never overrides own occupied; occupied wins.
  void fuse(const MapDeltaMsg& delta);
  // Cells whose own value changed since the last call.
  MapDeltaMsg take_delta();
  const GridMap& grid() const;
  // Marks a disc as free (the robot's own footprint; a door just opened).
  void clear_disc(hal::Vec2 centre, double radius);
  // Marks the cells within half_width of the segment a-b as free, at every
  // level (a doorway whose leaf is gone: the LiDAR, close by, no longer
  // reaches the levels where the leaf was seen from afar).
  void clear_strip(hal::Vec2 a, hal::Vec2 b, double half_width);
  // An obstacle found by touch (the body stalled against it): the cell holding
  // p is occupied at every level of the band, as if the LiDAR had hit it
  // twice there; rays seeing it free at a level clear that level.
  void mark_obstacle(hal::Vec2 p);
  // Forgets such a mark: the cell holding p is free at every level after one
  // observation, until the LiDAR hits it again (and shared as such).
  void unmark_obstacle(hal::Vec2 p);
  size_t memory_bytes() const;
  const MapperStats& stats() const;
  // Own observations only (what take_delta reports), before fusion.
  Cell own_at(CellIndex c) const;
  // The band voxels of one column of the octree, bit l for the l-th voxel
  // from min_z up: observed at all, and occupied now (diagnostics, tests).
  struct BandColumn {
    uint64_t known = 0, occupied = 0;
  };
  BandColumn band_column(CellIndex c) const;
  int band_levels() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The run-length codec of MapDeltaMsg (pure; tested byte for byte).
MapDeltaMsg encode_delta(const std::vector<std::pair<uint32_t, Cell>>& changes);
std::vector<std::pair<uint32_t, Cell>> decode_delta(const MapDeltaMsg& msg);

}  // namespace dvlc::onboard
