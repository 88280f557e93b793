#pragma once
// Arm motion in joint space with OMPL (RRT-Connect, collision-checked against
// the body, the floor and the walls near the arm), plus numeric inverse
// kinematics for a position target of the end effector. The skills the agent
// needs: reach a door handle and make the opening motion; reach an object and
// pick it.
#include <functional>
#include <optional>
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
};

class ArmPlanner {
 public:
  ArmPlanner(const hal::ArmModel& model, const ArmPlanConfig& cfg);
  // Joint vector whose end effector is within ik_tolerance of (x, y, z) in the
  // body frame, near `seed_q`, within limits and collision-free.
  std::optional<hal::JointVector> inverse_kinematics(double x, double y, double z, const hal::JointVector& seed_q,
                                                     const PointCollision& collides) const;
  // Collision-free joint path from `from` to `to` (both included).
  std::optional<std::vector<hal::JointVector>> plan(const hal::JointVector& from, const hal::JointVector& to,
                                                    const PointCollision& collides) const;
  // Joint waypoints for a straight end-effector line (Cartesian), by IK at
  // each step.
  std::optional<std::vector<hal::JointVector>> straight_line(const hal::JointVector& from, double dx, double dy,
                                                             double dz, int steps,
                                                             const PointCollision& collides) const;

 private:
  hal::ArmModel model_;
  ArmPlanConfig cfg_;
};

}  // namespace dvlc::onboard
