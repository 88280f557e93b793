#include "onboard/planning/bspline_optimizer.hpp"

#include <ceres/ceres.h>
#include <ceres/cubic_interpolation.h>

#include <array>
#include <memory>

#include "onboard/planning/uniform_bspline.hpp"

namespace dvlc::onboard {
namespace {

using Grid = ceres::Grid2D<double, 1>;
using Interpolator = ceres::BiCubicInterpolator<Grid>;

// Weighted third difference (jerk) of four consecutive control points.
struct JerkCost {
  double w;
  template <typename T>
  bool operator()(const T* q0, const T* q1, const T* q2, const T* q3, T* r) const {
    for (int k = 0; k < 2; ++k) r[k] = T(w) * (q3[k] - T(3) * q2[k] + T(3) * q1[k] - q0[k]);
    return true;
  }
};

// Weighted second difference (acceleration) of three control points.
struct AccelSmoothCost {
  double w;
  template <typename T>
  bool operator()(const T* q0, const T* q1, const T* q2, T* r) const {
    for (int k = 0; k < 2; ++k) r[k] = T(w) * (q2[k] - T(2) * q1[k] + q0[k]);
    return true;
  }
};

// Clearance of the curve point at u of the segment q0..q3.
struct ClearanceCost {
  const Interpolator* field;
  std::array<double, 4> basis;
  double col0, row0, inv_res;  // field cell (0,0)'s centre, 1 / resolution
  double safe, w;
  template <typename T>
  bool operator()(const T* q0, const T* q1, const T* q2, const T* q3, T* r) const {
    const T x = T(basis[0]) * q0[0] + T(basis[1]) * q1[0] + T(basis[2]) * q2[0] + T(basis[3]) * q3[0];
    const T y = T(basis[0]) * q0[1] + T(basis[1]) * q1[1] + T(basis[2]) * q2[1] + T(basis[3]) * q3[1];
    T d;
    field->Evaluate((y - T(row0)) * T(inv_res), (x - T(col0)) * T(inv_res), &d);
    r[0] = d < T(safe) ? T(w) * (T(safe) - d) : T(0);
    return true;
  }
};

// Velocity control point above the limit: w * (|v|^2 - vmax^2) when positive.
struct VelocityLimitCost {
  double inv_dt, vmax, w;
  template <typename T>
  bool operator()(const T* q0, const T* q1, T* r) const {
    const T vx = (q1[0] - q0[0]) * T(inv_dt), vy = (q1[1] - q0[1]) * T(inv_dt);
    const T e = vx * vx + vy * vy - T(vmax * vmax);
    r[0] = e > T(0) ? T(w) * e : T(0);
    return true;
  }
};

struct AccelLimitCost {
  double inv_dt2, amax, w;
  template <typename T>
  bool operator()(const T* q0, const T* q1, const T* q2, T* r) const {
    const T ax = (q2[0] - T(2) * q1[0] + q0[0]) * T(inv_dt2), ay = (q2[1] - T(2) * q1[1] + q0[1]) * T(inv_dt2);
    const T e = ax * ax + ay * ay - T(amax * amax);
    r[0] = e > T(0) ? T(w) * e : T(0);
    return true;
  }
};

// Pull of a point towards a target (end point, guidance).
struct EndCost {
  double tx, ty, w;
  template <typename T>
  bool operator()(const T* q, T* r) const {
    r[0] = T(w) * (q[0] - T(tx));
    r[1] = T(w) * (q[1] - T(ty));
    return true;
  }
};

}  // namespace

BsplineOptimizerResult optimize_bspline(const std::vector<hal::Vec2>& ctrl, int fixed_front, int fixed_back,
                                        const DistanceField& field, const BsplineOptimizerConfig& cfg,
                                        std::optional<hal::Vec2> end_target) {
  BsplineOptimizerResult out;
  out.control_points = ctrl;
  const int n = static_cast<int>(ctrl.size());
  if (n < 4 || field.empty() || fixed_front + fixed_back >= n) return out;

  std::vector<std::array<double, 2>> q(n);
  for (int i = 0; i < n; ++i) q[i] = {ctrl[i].x, ctrl[i].y};

  const Grid grid(field.values().data(), 0, field.height(), 0, field.width());
  const Interpolator interp(grid);
  const hal::Vec2 c0 = field.first_centre();

  ceres::Problem problem;
  for (int i = 0; i < n; ++i) problem.AddParameterBlock(q[i].data(), 2);
  for (int i = 0; i + 3 < n; ++i)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<JerkCost, 2, 2, 2, 2, 2>(new JerkCost{cfg.w_jerk}),
                             nullptr, q[i].data(), q[i + 1].data(), q[i + 2].data(), q[i + 3].data());
  const double inv_dt = 1.0 / cfg.dt;
  for (int i = 0; i + 2 < n; ++i) {
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<AccelSmoothCost, 2, 2, 2, 2>(new AccelSmoothCost{cfg.w_accel}), nullptr,
        q[i].data(), q[i + 1].data(), q[i + 2].data());
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<AccelLimitCost, 1, 2, 2, 2>(
                                 new AccelLimitCost{inv_dt * inv_dt, cfg.max_accel, cfg.w_feasibility}),
                             nullptr, q[i].data(), q[i + 1].data(), q[i + 2].data());
  }
  for (int i = 0; i + 1 < n; ++i)
    problem.AddResidualBlock(new ceres::AutoDiffCostFunction<VelocityLimitCost, 1, 2, 2>(
                                 new VelocityLimitCost{inv_dt, cfg.max_speed, cfg.w_feasibility}),
                             nullptr, q[i].data(), q[i + 1].data());
  const int samples = std::max(1, cfg.samples_per_segment);
  for (int i = 0; i + 3 < n; ++i)
    for (int s = 0; s < samples; ++s) {
      // Segment 0 starts at the fixed current state: sample its interior only.
      const double u = (s + (i == 0 ? 1.0 : 0.0)) / samples;
      auto* cost = new ClearanceCost{&interp,  bspline_position_basis(std::min(u, 1.0)),
                                     c0.x,     c0.y,
                                     1.0 / field.resolution(), cfg.safe_distance,
                                     cfg.w_clearance};
      problem.AddResidualBlock(new ceres::AutoDiffCostFunction<ClearanceCost, 1, 2, 2, 2, 2>(cost), nullptr,
                               q[i].data(), q[i + 1].data(), q[i + 2].data(), q[i + 3].data());
    }
  if (cfg.w_guide > 0)
    for (int i = fixed_front; i < n - fixed_back; ++i)
      problem.AddResidualBlock(
          new ceres::AutoDiffCostFunction<EndCost, 2, 2>(new EndCost{ctrl[i].x, ctrl[i].y, cfg.w_guide}), nullptr,
          q[i].data());
  if (end_target && fixed_back == 0)
    problem.AddResidualBlock(
        new ceres::AutoDiffCostFunction<EndCost, 2, 2>(new EndCost{end_target->x, end_target->y, cfg.w_end}),
        nullptr, q[n - 1].data());
  for (int i = 0; i < fixed_front; ++i) problem.SetParameterBlockConstant(q[i].data());
  for (int i = n - fixed_back; i < n; ++i) problem.SetParameterBlockConstant(q[i].data());

  ceres::Solver::Options opt;
  opt.linear_solver_type = ceres::DENSE_NORMAL_CHOLESKY;
  opt.max_num_iterations = cfg.max_iterations;
  opt.function_tolerance = cfg.function_tolerance;
  opt.num_threads = 1;
  opt.logging_type = ceres::SILENT;
  opt.minimizer_progress_to_stdout = false;
  ceres::Solver::Summary summary;
  ceres::Solve(opt, &problem, &summary);

  out.converged = summary.IsSolutionUsable();
  out.iterations = static_cast<int>(summary.iterations.size());
  out.initial_cost = summary.initial_cost;
  out.final_cost = summary.final_cost;
  for (int i = 0; i < n; ++i) out.control_points[i] = {q[i][0], q[i][1]};
  return out;
}

}  // namespace dvlc::onboard
