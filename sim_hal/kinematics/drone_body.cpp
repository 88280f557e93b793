#include "sim_hal/kinematics/drone_body.hpp"

#include <algorithm>
#include <cmath>

#include "sim_hal/kinematics/collision_sweep.hpp"

namespace dvlc::sim {

DroneBody::DroneBody(int robot_id, const hal::Pose& start, DroneParams params) : Body(robot_id), params_(params) {
  set_pose(start);
  if (start.z == 0) pose_.z = params_.start_altitude;
}

void DroneBody::set_pose(const hal::Pose& p) {
  pose_ = p;
  pose_.z = std::clamp(p.z, params_.min_altitude, params_.max_altitude);
  if (p.z == 0) pose_.z = params_.start_altitude;
  vel_ = {};
}

void DroneBody::command(double vx, double vy, double vz, double yaw_rate) {
  const double s = std::hypot(vx, vy);
  const double k = s > params_.max_speed ? params_.max_speed / s : 1.0;
  cmd_vel_ = {vx * k, vy * k};
  cmd_vz_ = std::clamp(vz, -params_.max_climb_rate, params_.max_climb_rate);
  cmd_yaw_rate_ = std::clamp(yaw_rate, -params_.max_yaw_rate, params_.max_yaw_rate);
}

void DroneBody::step(double dt, World& world) {
  // Acceleration-limited velocity tracking.
  const double ex = cmd_vel_.x - vel_.x, ey = cmd_vel_.y - vel_.y;
  const double e = std::hypot(ex, ey), dv = params_.max_accel * dt;
  if (e <= dv) vel_ = cmd_vel_;
  else vel_ = {vel_.x + ex / e * dv, vel_.y + ey / e * dv};

  // Altitude first (a descent onto a table top is refused), then the plane.
  const double z_new = std::clamp(pose_.z + cmd_vz_ * dt, params_.min_altitude, params_.max_altitude);
  const Vec2 here{pose_.x, pose_.y};
  if (!world.collides(here, params_.radius, z_new - params_.clearance_below, z_new + params_.height_above))
    pose_.z = z_new;
  const double z0 = pose_.z - params_.clearance_below, z1 = pose_.z + params_.height_above;
  const Vec2 to{pose_.x + vel_.x * dt, pose_.y + vel_.y * dt};
  const SweepResult r = sweep_circle(world, here, to, params_.radius, z0, z1);
  stats_.distance_m += std::hypot(r.reached.x - here.x, r.reached.y - here.y);
  pose_.x = r.reached.x;
  pose_.y = r.reached.y;
  pose_.yaw = std::remainder(pose_.yaw + cmd_yaw_rate_ * dt, 2 * M_PI);
  blocked_ = r.blocked;
  if (r.blocked) {
    vel_ = {};
    ++stats_.collisions;
    world.record_collision(robot_id(), r.reached, r.prim);
  }
}

}  // namespace dvlc::sim
