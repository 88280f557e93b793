#pragma once
// Turns a high-level target p* into motion: A* for the route on the map, the
// body's local planner for each control step, commands through the HAL.
// Replans as the map grows; reports arrival or failure.
#include <memory>
#include <utility>
#include <optional>
#include <vector>

#include "hal/robot_hal.hpp"
#include "onboard/agent/agent_config.hpp"
#include "onboard/agent/stall_detector.hpp"
#include "onboard/planning/astar.hpp"
#include "onboard/planning/local_planner.hpp"

namespace dvlc::onboard {

enum class MotionStatus { Idle, Moving, Arrived, Failed };

struct MotionStats {
  uint64_t plans = 0, plan_failures = 0, blocked = 0, stalls = 0, tight_plans = 0;
  double distance_m = 0;
};

class MotionController {
 public:
  MotionController(const AgentConfig& cfg, hal::RobotHal& hal);
  // Starts moving to `goal`; false (and no motion) when no route exists.
  bool go_to(const GridMap& map, const hal::Pose& pose, hal::Vec2 goal, double tolerance);
  void stop();
  // One control step.
  MotionStatus update(const GridMap& map, const hal::Pose& pose, double t_s);
  // Straight ahead at v (ground base, m/s) for one step, no route: edging up
  // to something within reach. The same geofence and speed limits as every
  // planned command.
  void creep(const hal::Pose& pose, double v);
  // Turns the body in place towards a bearing (ground base); true when facing.
  bool face(const hal::Pose& pose, double yaw, double tolerance = 0.08);
  // Scales every motion command (1 = as planned, 0 = hold where it is, e.g.
  // with no fresh LiDAR sweep); a held body is not "stuck".
  void set_speed_factor(double f) { speed_factor_ = f; }
  MotionStatus status() const { return status_; }
  std::optional<hal::Vec2> goal() const { return goal_; }
  const MotionStats& stats() const { return stats_; }
  // Path length of a route from pose to goal on the map (m), or nothing.
  std::optional<double> route_length(const GridMap& map, hal::Vec2 from, hal::Vec2 to);
  // Where the body pushed against something it could not pass (see
  // StallDetector) since the last call: for the map to mark as obstacles.
  std::vector<hal::Vec2> take_contacts() { return std::exchange(contacts_, {}); }

 private:
  void command(const VelocityCommand& c, const hal::Pose& pose);
  void back_off(const hal::Pose& pose);
  bool mapped_obstacle_towards(const GridMap& map, const hal::Pose& pose, hal::Vec2 dir) const;
  VelocityCommand escape(const GridMap& map, const hal::Pose& pose) const;
  bool replan(const GridMap& map, const hal::Pose& pose);

  const AgentConfig& cfg_;
  hal::RobotHal& hal_;
  Astar astar_;
  // The same with the inflation cut to the body's radius plus a few cm: the
  // fallback for a tight doorway the margin closes (a route is tried there
  // only when the normal one fails).
  AstarConfig tight_cfg_;
  Astar astar_tight_;
  std::unique_ptr<LocalPlanner> local_;
  std::optional<hal::Vec2> goal_;
  double tolerance_ = 0.3;
  MotionStatus status_ = MotionStatus::Idle;
  double last_plan_t_ = -1e9;
  double last_t_ = -1;
  hal::Pose last_pose_;
  hal::Vec2 velocity_;
  int blocked_count_ = 0;
  double speed_factor_ = 1.0;
  double stuck_since_ = -1;
  hal::Vec2 stuck_ref_;
  MotionStats stats_;
  StallDetector stall_;
  hal::Vec2 commanded_;                // world-frame velocity of the last command
  std::vector<hal::Vec2> contacts_;
  hal::Vec2 away_;                     // unit vector from the last contact
  double back_off_until_ = -1;
};

}  // namespace dvlc::onboard
