#pragma once
// Arm motion in joint space with OMPL (RRT-Connect, collision-checked against
// the body, the floor and the walls near the arm), plus numeric inverse
// kinematics for a position target of the end effector. The skills the agent
// needs: reach a door handle and make the opening motion; reach an object and
// pick it.
#include <array>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hal/arm_model.hpp"

namespace dvlc::onboard {

// Is the point (body frame) in collision with the world? The planner checks
// points along each link.
using PointCollision = std::function<bool(double x, double y, double z)>;

struct ArmPlanConfig {
  double timeout_s = 0.5;
  double ik_tolerance = 0.01;  // m
  unsigned seed = 1;
  int ik_restarts = 30;             // random restarts after the seed fails
  double motion_resolution = 0.02;  // rad: largest joint step between checked states
  double link_sample_spacing = 0.04;  // m between collision points on a link
};

struct ArmPlannerStats {
  size_t ik_calls = 0, ik_failures = 0;
  size_t plans = 0, plan_failures = 0, direct_plans = 0;
  size_t last_raw_waypoints = 0, last_waypoints = 0;
};

using Vec3 = std::array<double, 3>;

class ArmPlanner {
 public:
  ArmPlanner(const hal::ArmModel& model, const ArmPlanConfig& cfg);
  // Joint vector whose end effector is within ik_tolerance of (x, y, z) in the
  // body frame, near `seed_q`, within limits and collision-free.
  std::optional<hal::JointVector> inverse_kinematics(double x, double y, double z, const hal::JointVector& seed_q,
                                                     const PointCollision& collides) const;
  // The same, preferring the tool's z axis along `approach` (a unit vector in
  // the body frame): the position must be within tolerance, the direction is
  // matched as well as it can be.
  std::optional<hal::JointVector> inverse_kinematics(double x, double y, double z, const Vec3& approach,
                                                     const hal::JointVector& seed_q,
                                                     const PointCollision& collides) const;
  // Collision-free joint path from `from` to `to` (both included), joined
  // linearly in joint space: the first attempt is the direct motion, then
  // RRT-Connect (OMPL) within cfg.timeout_s, then shortcutting.
  std::optional<std::vector<hal::JointVector>> plan(const hal::JointVector& from, const hal::JointVector& to,
                                                    const PointCollision& collides) const;
  // Joint waypoints for a straight end-effector line (Cartesian), by IK at
  // each step.
  std::optional<std::vector<hal::JointVector>> straight_line(const hal::JointVector& from, double dx, double dy,
                                                             double dz, int steps,
                                                             const PointCollision& collides) const;

  // Within limits and no link point in collision (links 1..6; the base link
  // from the mount to the shoulder is part of the body).
  bool state_valid(const hal::JointVector& q, const PointCollision& collides) const;
  // Every state on the straight joint-space motion a-b, at motion_resolution.
  bool motion_valid(const hal::JointVector& a, const hal::JointVector& b, const PointCollision& collides) const;
  // Inserts states so that no joint moves more than max_step between two.
  static std::vector<hal::JointVector> interpolate(const std::vector<hal::JointVector>& path, double max_step);
  const hal::ArmModel& model() const { return model_; }
  const ArmPlannerStats& stats() const { return stats_; }
  std::string status() const;

 private:
  std::optional<hal::JointVector> solve_ik(const Vec3& target, const Vec3* approach, double approach_weight,
                                           const hal::JointVector& seed_q, const PointCollision& collides,
                                           bool restarts) const;

  hal::ArmModel model_;
  ArmPlanConfig cfg_;
  mutable ArmPlannerStats stats_;
};

}  // namespace dvlc::onboard
