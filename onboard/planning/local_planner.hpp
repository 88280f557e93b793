#pragma once
// The local planner of a body: it follows the global route and returns the
// velocity command for this control step. Drones: B-spline trajectory
// optimisation in the spirit of EGO-Planner (Ceres). Ground base: a path
// follower with obstacle checks.
#include <memory>
#include <optional>
#include <vector>

#include "hal/types.hpp"
#include "onboard/mapping/grid_map.hpp"

namespace dvlc::onboard {

struct VelocityCommand {
  double vx = 0, vy = 0;  // world frame (drone)
  double v = 0, omega = 0;  // body frame (base)
  bool done = false;       // goal reached within tolerance
  bool blocked = false;    // no safe way forward; replan
};

struct LocalPlannerConfig {
  double max_speed = 2.0;
  double max_accel = 2.0;
  double max_yaw_rate = 1.5;
  double radius = 0.3;
  double goal_tolerance = 0.3;
  double replan_period_s = 0.5;
};

class LocalPlanner {
 public:
  virtual ~LocalPlanner() = default;
  // A new global route (world points, start to goal).
  virtual void set_path(const std::vector<hal::Vec2>& path) = 0;
  // The command for this step, given the pose, current velocity and the map.
  virtual VelocityCommand step(const GridMap& map, const hal::Pose& pose, hal::Vec2 velocity, double t_s) = 0;
  virtual void clear() = 0;
};

std::unique_ptr<LocalPlanner> make_drone_planner(const LocalPlannerConfig& cfg);
std::unique_ptr<LocalPlanner> make_base_follower(const LocalPlannerConfig& cfg);

}  // namespace dvlc::onboard
