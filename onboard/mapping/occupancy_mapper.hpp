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
  double voxel = 0.1;       // octree resolution (m), equal to the grid's
  double max_range = 12.0;  // rays longer than this are cut (free up to it)
  double min_z = 0.15;      // obstacle band for the 2D projection (m)
  double max_z = 2.0;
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
  size_t memory_bytes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The run-length codec of MapDeltaMsg (pure; tested byte for byte).
MapDeltaMsg encode_delta(const std::vector<std::pair<uint32_t, Cell>>& changes);
std::vector<std::pair<uint32_t, Cell>> decode_delta(const MapDeltaMsg& msg);

}  // namespace dvlc::onboard
