#pragma once
// The drone's local planner, in the spirit of EGO-Planner: a uniform cubic
// B-spline over the next few metres of the global route (control points
// initialised along the route with a trapezoidal speed profile, starting at
// the current state), optimised for smoothness, clearance and feasibility
// (bspline_optimizer), replanned every replan_period_s or when the remaining
// trajectory meets an occupied cell. step() samples the spline, adds a small
// position feedback and clamps to max_speed and max_accel; when the
// optimisation fails it falls back to pure pursuit on the route.
#include <string>
#include <vector>

#include "onboard/planning/astar.hpp"
#include "onboard/planning/bspline_optimizer.hpp"
#include "onboard/planning/distance_field.hpp"
#include "onboard/planning/local_planner.hpp"
#include "onboard/planning/path_tracker.hpp"
#include "onboard/planning/uniform_bspline.hpp"

namespace dvlc::onboard {

struct DroneTrajectoryStats {
  size_t steps = 0;
  size_t replans = 0;
  size_t optimisation_failures = 0;  // collision or solver failure
  size_t fallback_steps = 0;          // pure pursuit used
  size_t blocked_steps = 0;
  size_t local_detours = 0;  // local A* used as the reference
  int last_control_points = 0;
  int last_iterations = 0;
};

class DroneTrajectoryPlanner : public LocalPlanner {
 public:
  static constexpr double kKnotInterval = 0.3;  // s
  static constexpr double kHorizon = 7.0;       // m of route per plan
  static constexpr int kMaxControlPoints = 25;
  static constexpr double kCruiseFraction = 0.8;  // of max_speed for the initial profile
  static constexpr double kProfileAccelFraction = 0.5;
  static constexpr double kPositionGain = 1.2;  // 1/s
  static constexpr double kFieldMargin = 2.0;   // m around the horizon
  static constexpr double kJoinDistance = 0.8;  // m: the plan joins the route this far ahead

  explicit DroneTrajectoryPlanner(const LocalPlannerConfig& cfg);
  void set_path(const std::vector<hal::Vec2>& path) override;
  VelocityCommand step(const GridMap& map, const hal::Pose& pose, hal::Vec2 velocity, double t_s) override;
  void clear() override;

  // Plans from the given state now (step() calls it when due). Returns false
  // when the optimised trajectory is not collision-free.
  bool replan(const GridMap& map, hal::Vec2 p, hal::Vec2 v, double t_s);
  const UniformBspline& trajectory() const { return traj_; }
  bool has_trajectory() const { return traj_ok_; }
  const DroneTrajectoryStats& stats() const { return stats_; }
  std::string status() const;

 private:
  // Initial control points along the route from p (after the 3 start points).
  // When the route ahead meets an obstacle (the map changed since the route
  // was planned), the reference is a local A* detour instead.
  std::vector<hal::Vec2> initial_control_points(const GridMap& map, hal::Vec2 p, hal::Vec2 v, hal::Vec2 a,
                                                bool& reaches_goal);
  bool trajectory_collides(const GridMap& map, double from_t) const;
  bool route_blocked_ahead(const GridMap& map, double dist) const;
  hal::Vec2 pure_pursuit(hal::Vec2 p) const;
  VelocityCommand limit(hal::Vec2 desired, double dt);

  LocalPlannerConfig cfg_;
  BsplineOptimizerConfig opt_cfg_;
  Astar local_astar_;
  PathTracker route_;
  DistanceField field_;
  UniformBspline traj_;
  bool traj_ok_ = false;
  double plan_t_ = 0;
  bool has_last_ = false;
  double last_t_ = 0;
  hal::Vec2 last_cmd_;
  DroneTrajectoryStats stats_;
};

}  // namespace dvlc::onboard
