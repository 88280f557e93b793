#pragma once
// The world's obstacles as seen by rays and bodies: every wall segment, door
// panel, door frame part and object is an oriented box in the floor plane
// with a z-range. A uniform grid over the plane lists, per cell, the boxes
// that may overlap it (compressed rows, built once). Boxes that move (door
// panels) are registered over every place they can ever occupy, so moving one
// is an O(1) update of its box and never a rebuild.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "hal/types.hpp"

namespace dvlc::sim {

using hal::Vec2;

enum PrimKind : uint8_t {
  kPrimWall = 1,       // full-height wall segment
  kPrimDoorPanel = 2,  // the door leaf (closed, swinging or open)
  kPrimDoorFrame = 4,  // jambs and lintel of a doorway (seen by cameras only)
  kPrimObject = 8,     // an object of the scenario
};
using PrimMask = uint8_t;
constexpr PrimMask kMaskSolid = kPrimWall | kPrimDoorPanel | kPrimObject;  // bodies, LiDAR
constexpr PrimMask kMaskAll = kMaskSolid | kPrimDoorFrame;                 // cameras

// Instance ids (per-pixel id images and event texts): 0 is floor or ceiling.
constexpr uint32_t kWallIdBase = 1;        // + wall segment index
constexpr uint32_t kDoorIdBase = 10000;    // + door index (panel and frame)
constexpr uint32_t kObjectIdBase = 20000;  // + object index

// Oriented box: centre, unit axis of its local x, half extents along local x/y.
struct Box2 {
  double cx = 0, cy = 0, ux = 1, uy = 0, hx = 0, hy = 0;
  // Box around segment a-b, extended by `ext_a`/`ext_b` beyond its ends.
  static Box2 around_segment(Vec2 a, Vec2 b, double half_thickness, double ext_a = 0, double ext_b = 0);
  static Box2 from_centre(Vec2 c, double yaw, double size_x, double size_y);
  std::array<Vec2, 4> corners() const;
};

struct Aabb {
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  static Aabb of(const Box2& b);
  void expand(const Aabb& o);
};

struct Primitive {
  Box2 box;
  float z0 = 0, z1 = 0;
  PrimKind kind = kPrimWall;
  int index = 0;          // wall segment, door or object index
  uint32_t instance = 0;  // instance id
  int sub = 0;            // door frame: 0/1 jambs, 2 lintel
};

// Distance along a ray (origin o, unit direction d) over which it is inside
// the box: [t_in, t_out] with t_out >= max(t_in, 0); nullopt when missed.
// `face` is 0 when entering through a local-x face, 1 for a local-y face.
struct RayInterval {
  double t_in = 0, t_out = 0;
  int face = 0;
};
std::optional<RayInterval> intersect_ray_box(Vec2 o, Vec2 d, const Box2& b);
// True when the circle overlaps the box.
bool circle_overlaps_box(Vec2 c, double r, const Box2& b);

class ObstacleMap {
 public:
  static constexpr double kCellSize = 0.5;

  // Adds a primitive registered over `region` (its own box when omitted).
  int add(const Primitive& p, std::optional<Aabb> region = std::nullopt);
  // Builds the grid; call once after every add().
  void finalize();
  // Moves a primitive within the region it was registered over.
  void update_box(int prim, const Box2& box);

  // First primitive of `mask` overlapping the vertical cylinder, or nullopt.
  std::optional<int> first_overlap(Vec2 c, double r, double z0, double z1, PrimMask mask) const;

  const std::vector<Primitive>& prims() const { return prims_; }
  const Primitive& prim(int i) const { return prims_[i]; }
  // Grid geometry and contents, for ray traversal.
  double origin_x() const { return ox_; }
  double origin_y() const { return oy_; }
  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::span<const uint32_t> cell(int ix, int iy) const {
    const size_t c = static_cast<size_t>(iy) * nx_ + ix;
    return {items_.data() + offsets_[c], items_.data() + offsets_[c + 1]};
  }
  uint64_t version() const { return version_; }

 private:
  std::vector<Primitive> prims_;
  std::vector<Aabb> regions_;
  double ox_ = 0, oy_ = 0;
  int nx_ = 0, ny_ = 0;
  std::vector<uint32_t> offsets_, items_;
  uint64_t version_ = 0;
};

}  // namespace dvlc::sim
