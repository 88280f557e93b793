#include "sim_hal/world/door_model.hpp"

#include <algorithm>
#include <cmath>

namespace dvlc::sim {

const char* to_string(DoorPhase p) {
  switch (p) {
    case DoorPhase::Closed: return "closed";
    case DoorPhase::Opening: return "opening";
    case DoorPhase::Open: return "open";
  }
  return "?";
}

DoorModel::DoorModel(const Door& door, int index, const DoorParams& params)
    : id_(door.id), index_(index), params_(params), a_(door.a), b_(door.b) {
  width_ = std::hypot(b_.x - a_.x, b_.y - a_.y);
  u_ = width_ > 0 ? Vec2{(b_.x - a_.x) / width_, (b_.y - a_.y) / width_} : Vec2{1, 0};
  n_ = {-u_.y, u_.x};
  if (door.state == DoorState::Open) {
    phase_ = DoorPhase::Open;
    angle_ = params_.open_angle;
  }
}

Box2 DoorModel::panel_box() const {
  // Leaf direction: the door axis rotated by the swing angle towards the side.
  const double c = std::cos(angle_), s = std::sin(angle_) * side_;
  const Vec2 dir{u_.x * c - u_.y * s, u_.y * c + u_.x * s};
  const Vec2 tip{a_.x + dir.x * width_, a_.y + dir.y * width_};
  return Box2::around_segment(a_, tip, params_.panel_thickness / 2);
}

Aabb DoorModel::swing_region() const {
  const double r = width_ + params_.panel_thickness;
  return {a_.x - r, a_.y - r, a_.x + r, a_.y + r};
}

Vec3 DoorModel::handle_point(int side) const {
  const double along = width_ - params_.handle_inset;
  const double off = params_.handle_offset * (side >= 0 ? 1 : -1);
  return {a_.x + u_.x * along + n_.x * off, a_.y + u_.y * along + n_.y * off, params_.handle_height};
}

double DoorModel::plane_distance(Vec2 p) const { return (p.x - a_.x) * n_.x + (p.y - a_.y) * n_.y; }

bool DoorModel::engaged(int robot) const { return grasps_.count(robot) > 0; }

bool DoorModel::observe_end_effector(int robot, const Vec3& ee) {
  if (phase_ != DoorPhase::Closed) {
    grasps_.erase(robot);
    return false;
  }
  const double dist = plane_distance({ee.x, ee.y});
  auto it = grasps_.find(robot);
  if (it == grasps_.end()) {
    for (int side : {1, -1}) {
      const Vec3 h = handle_point(side);
      const double d = std::sqrt((ee.x - h.x) * (ee.x - h.x) + (ee.y - h.y) * (ee.y - h.y) + (ee.z - h.z) * (ee.z - h.z));
      if (d <= params_.grasp_radius && dist * side > 0) {
        grasps_[robot] = Grasp{side, dist * side};
        return false;
      }
    }
    return false;
  }
  Grasp& g = it->second;
  const Vec3 h = handle_point(g.side);
  const double along = (ee.x - h.x) * u_.x + (ee.y - h.y) * u_.y;
  const double lateral = std::hypot(along, ee.z - h.z);
  const double off = dist * g.side;
  if (lateral > params_.grasp_radius || off <= 0) {
    grasps_.erase(it);
    return false;
  }
  g.closest = std::min(g.closest, off);
  if (off >= g.closest + params_.pull_distance) {
    const int side = g.side;
    grasps_.clear();
    if (failed_pulls_ + 1 < params_.pulls_to_open) {
      ++failed_pulls_;  // the latch held: the handle slips out of the grasp
      return false;
    }
    open(side);
    return true;
  }
  return false;
}

void DoorModel::open(int side) {
  if (phase_ != DoorPhase::Closed) return;
  side_ = side >= 0 ? 1 : -1;
  phase_ = DoorPhase::Opening;
}

bool DoorModel::step(double dt) {
  if (phase_ != DoorPhase::Opening) return false;
  angle_ = std::min(params_.open_angle, angle_ + params_.open_angle * dt / params_.swing_time_s);
  if (angle_ >= params_.open_angle) phase_ = DoorPhase::Open;
  return true;
}

}  // namespace dvlc::sim
