#pragma once
// Pinhole RGB cameras by column ray casting. Each image column is one 2D ray
// (every pixel of a pinhole column shares its azimuth); its hit list, front to
// back, is turned into contiguous runs of rows from each box's z-range, so a
// nearer surface hides a farther one and a low object is seen from above.
// Rows no box covers are floor or ceiling.
//
// Colours: walls tinted per room (the room on the camera's side of the wall),
// floor tinted per room and ceiling light grey, all low saturation and shaded
// by distance (never a reserved colour); closed door leaves in
// kClosedDoorColour with a kDoorHandleColour handle patch; open doors framed
// (jambs, lintel, leaf) in kOpenDoorColour; objects flat in their exact class
// colour with their label written over the upper part when large enough.
// A per-pixel instance-id image (obstacle_map.hpp ids) is for scoring only.
#include <cstdint>
#include <vector>

#include "hal/object_vocabulary.hpp"
#include "hal/types.hpp"
#include "sim_hal/sensors/ray_caster.hpp"

namespace dvlc::sim {

class World;

struct InstanceImage {
  hal::Time stamp{0};
  int width = 0, height = 0;
  std::vector<uint16_t> ids;  // row-major
  uint16_t at(int u, int v) const { return ids[static_cast<size_t>(v) * width + u]; }
};

struct CameraParams {
  bool labels = true;         // write class labels on objects
  double room_cell = 0.2;     // resolution of the room lookup for tints
};

struct CameraStats {
  uint64_t frames = 0;
  uint64_t labels = 0;
};

class CameraSim {
 public:
  explicit CameraSim(const World& world, CameraParams params = {});

  // The view of camera `info` on a body at `body` (eye at body.z + mount).
  void render(const hal::Pose& body, const hal::CameraInfo& info, hal::Image& rgb, InstanceImage* ids,
              hal::Time stamp = hal::Time{0});

  // Front, left, back, right: 90 degree cameras at `mount_height`.
  static std::vector<hal::CameraInfo> standard_rig(double mount_height, int width = 320, int height = 240);

  // Room-tinted colours, exposed for tests (never reserved colours).
  hal::Rgb wall_colour(int room, double distance, double facing) const;
  hal::Rgb floor_colour(int room, double distance) const;
  int room_index_at(double x, double y) const;
  const CameraStats& stats() const { return stats_; }

 private:
  void prepare(const hal::CameraInfo& info);
  void draw_labels(hal::Image& rgb, const std::vector<uint16_t>& ids);

  const World& world_;
  CameraParams params_;
  RayCaster caster_;
  std::vector<RayHit> hits_;
  // Per-column tables of the prepared intrinsics.
  int width_ = 0, height_ = 0;
  double hfov_ = 0;
  std::vector<double> col_angle_, col_k_;
  std::vector<uint8_t> filled_;
  std::vector<uint16_t> scratch_ids_;
  // Room lookup raster.
  int rnx_ = 0, rny_ = 0;
  std::vector<int16_t> room_raster_;
  CameraStats stats_;
};

}  // namespace dvlc::sim
