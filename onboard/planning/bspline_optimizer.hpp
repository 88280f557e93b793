#pragma once
// EGO-Planner-style optimisation of a uniform cubic B-spline's control points
// (Ceres, automatic differentiation): smoothness on the jerk and acceleration
// differences of the control points, clearance from the signed distance
// field (penalised below a safe distance, at samples along the curve),
// feasibility on the velocity and acceleration control points above the
// limits, a weak pull of every free point towards its initial position on
// the route (guidance), and a pull of a free end point towards its target.
// Ceres stays in the .cpp.
#include <optional>
#include <vector>

#include "hal/types.hpp"
#include "onboard/planning/distance_field.hpp"

namespace dvlc::onboard {

struct BsplineOptimizerConfig {
  double dt = 0.3;             // knot interval (s)
  double max_speed = 2.0;      // m/s, penalised above
  double max_accel = 2.0;      // m/s^2, penalised above
  double safe_distance = 0.6;  // m, clearance penalised below
  double w_jerk = 1.0;
  double w_accel = 0.3;
  double w_clearance = 8.0;
  double w_feasibility = 2.0;
  double w_end = 2.0;
  double w_guide = 0.5;  // pull of each free point towards its initial position
  int samples_per_segment = 3;
  int max_iterations = 30;
  double function_tolerance = 1e-4;  // relative cost change that ends the solve
};

struct BsplineOptimizerResult {
  bool converged = false;  // Ceres reported a usable solution
  int iterations = 0;
  double initial_cost = 0, final_cost = 0;
  std::vector<hal::Vec2> control_points;
};

// Optimises ctrl; the first fixed_front and last fixed_back points stay put.
// When end_target is set (and fixed_back == 0) the last point is pulled to it.
BsplineOptimizerResult optimize_bspline(const std::vector<hal::Vec2>& ctrl, int fixed_front, int fixed_back,
                                        const DistanceField& field, const BsplineOptimizerConfig& cfg,
                                        std::optional<hal::Vec2> end_target = std::nullopt);

}  // namespace dvlc::onboard
