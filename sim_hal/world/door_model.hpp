#pragma once
// A door at run time: closed, opening (swinging) or open, and the rule by
// which an arm opens it.
//
// Geometry: the doorway segment a-b of the scenario; the hinge is at `a`, the
// latch at `b`. The leaf swings about the hinge towards the side it
// is pulled from, over `swing_time_s`, until it lies almost flat against the
// wall (open_angle), clear of the doorway.
//
// Opening rule (one rule, tested):
//  1. Handle points: one on each face of the closed leaf, `handle_inset` from
//     the latch end along the door, at `handle_height`, `handle_offset` off
//     the door plane.
//  2. Grasp: an end effector that comes within `grasp_radius` of a handle
//     point engages the door on that side; its closest approach to the door
//     plane while engaged is remembered.
//  3. Release: while engaged, moving the end effector more than
//     `grasp_radius` from the handle within the door plane (along the door or
//     up/down), or to the other side of the plane, releases it.
//  4. Open: while engaged, pulling the end effector `pull_distance` away from
//     the door plane (on the engaged side), measured from that closest
//     approach, opens the door towards that side. The pull must stay near the
//     handle (rule 3), so a straight Cartesian pull works and a wide
//     joint-space swing may release the handle. Nothing else opens a door
//     (except a scripted open()).
#include <cmath>
#include <map>

#include "sim_hal/world/obstacle_map.hpp"
#include "sim_hal/world/scenario.hpp"

namespace dvlc::sim {

struct Vec3 {
  double x = 0, y = 0, z = 0;
};

struct DoorParams {
  double swing_time_s = 1.5;
  // A door opens until its leaf lies almost back against the wall, so that an
  // open door does not narrow the corridor it opens into.
  double open_angle = 0.96 * M_PI;
  double door_height = 2.1;
  double panel_thickness = 0.04;
  double handle_inset = 0.15;
  double handle_height = 1.0;
  double handle_offset = 0.06;
  double grasp_radius = 0.15;
  double pull_distance = 0.2;
  // Pulls that open the door (fault injection: a sticky latch). With N > 1
  // the first N-1 complete pulls release the handle and leave it closed.
  int pulls_to_open = 1;
};

enum class DoorPhase { Closed, Opening, Open };
const char* to_string(DoorPhase p);

class DoorModel {
 public:
  DoorModel(const Door& door, int index, const DoorParams& params = {});

  const std::string& id() const { return id_; }
  int index() const { return index_; }
  DoorPhase phase() const { return phase_; }
  bool blocks_passage() const { return phase_ != DoorPhase::Open; }
  double angle() const { return angle_; }  // 0 closed .. open_angle open
  int swing_side() const { return side_; }  // +1: towards the left of a->b
  Vec2 hinge() const { return a_; }
  Vec2 latch() const { return b_; }
  double width() const { return width_; }
  Vec2 axis() const { return u_; }      // unit a->b
  Vec2 normal() const { return n_; }    // unit, left of a->b
  const DoorParams& params() const { return params_; }

  // The leaf's current box, and the region it can ever occupy.
  Box2 panel_box() const;
  Aabb swing_region() const;
  // Handle point on the face of `side` (+1 / -1).
  Vec3 handle_point(int side) const;
  // Signed distance of a point from the door plane (positive on the left).
  double plane_distance(Vec2 p) const;

  // One end-effector sample of robot `robot`; true when it opens the door.
  bool observe_end_effector(int robot, const Vec3& ee);
  bool engaged(int robot) const;
  int failed_pulls() const { return failed_pulls_; }  // pulls the latch held
  // Starts the swing towards `side` (no-op unless closed).
  void open(int side);
  // The side an already open door's leaf stands on (set up only).
  void set_swing_side(int side) { side_ = side >= 0 ? 1 : -1; }
  // Advances the swing; true when the leaf moved.
  bool step(double dt);

 private:
  struct Grasp {
    int side = 0;
    double closest = 0;  // smallest distance from the plane while engaged
  };
  std::string id_;
  int index_ = 0;
  DoorParams params_;
  Vec2 a_, b_, u_, n_;
  double width_ = 0;
  DoorPhase phase_ = DoorPhase::Closed;
  double angle_ = 0;
  int side_ = 1;
  std::map<int, Grasp> grasps_;
  int failed_pulls_ = 0;
};

}  // namespace dvlc::sim
