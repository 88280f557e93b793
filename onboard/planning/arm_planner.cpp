#include "onboard/planning/arm_planner.hpp"

#include <Eigen/Dense>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <cstdio>
#include <random>

namespace dvlc::onboard {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr int kIkIterations = 200;
constexpr double kDamping = 0.05;
constexpr double kMaxIkStep = 0.25;      // rad per iteration
constexpr double kFdStep = 1e-6;         // finite differences
constexpr double kLineJointJump = 0.35;  // rad: largest joint change between line waypoints
constexpr double kPlannerRange = 1.0;    // rad: RRT-Connect step

// ompl::RNG::setSeed may be called once per process, before any RNG exists
// (arm planners of several robots may plan on several threads).
void seed_ompl_once(unsigned seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(seed);
  });
}

// A uniform sampler with its own seed, so that every plan() call with the
// same seed samples the same sequence (the process-wide seed alone would
// advance between calls).
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, unsigned seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

Vec3 position(const hal::Transform& t) { return {t.x(), t.y(), t.z()}; }
Vec3 tool_axis(const hal::Transform& t) { return {t(0, 2), t(1, 2), t(2, 2)}; }

}  // namespace

ArmPlanner::ArmPlanner(const hal::ArmModel& model, const ArmPlanConfig& cfg) : model_(model), cfg_(cfg) {}

bool ArmPlanner::state_valid(const hal::JointVector& q, const PointCollision& collides) const {
  if (!model_.within_limits(q)) return false;
  if (!collides) return true;
  const auto f = model_.link_frames(q);
  for (int i = 1; i < hal::kArmJoints; ++i) {
    const Vec3 a = position(f[i]), b = position(f[i + 1]);
    const double len = std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]) +
                                 (b[2] - a[2]) * (b[2] - a[2]));
    const int n = std::max(1, static_cast<int>(std::ceil(len / cfg_.link_sample_spacing)));
    for (int k = (i == 1 ? 0 : 1); k <= n; ++k) {
      const double s = double(k) / n;
      if (collides(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]), a[2] + s * (b[2] - a[2]))) return false;
    }
  }
  return true;
}

bool ArmPlanner::motion_valid(const hal::JointVector& a, const hal::JointVector& b,
                              const PointCollision& collides) const {
  double span = 0;
  for (int j = 0; j < hal::kArmJoints; ++j) span = std::max(span, std::abs(b[j] - a[j]));
  const int n = std::max(1, static_cast<int>(std::ceil(span / cfg_.motion_resolution)));
  for (int k = 0; k <= n; ++k) {
    hal::JointVector q;
    for (int j = 0; j < hal::kArmJoints; ++j) q[j] = a[j] + (b[j] - a[j]) * k / n;
    if (!state_valid(q, collides)) return false;
  }
  return true;
}

std::vector<hal::JointVector> ArmPlanner::interpolate(const std::vector<hal::JointVector>& path, double max_step) {
  std::vector<hal::JointVector> out;
  if (path.empty()) return out;
  out.push_back(path.front());
  for (size_t i = 1; i < path.size(); ++i) {
    double span = 0;
    for (int j = 0; j < hal::kArmJoints; ++j) span = std::max(span, std::abs(path[i][j] - path[i - 1][j]));
    const int n = std::max(1, static_cast<int>(std::ceil(span / max_step)));
    for (int k = 1; k <= n; ++k) {
      hal::JointVector q;
      for (int j = 0; j < hal::kArmJoints; ++j) q[j] = path[i - 1][j] + (path[i][j] - path[i - 1][j]) * k / n;
      out.push_back(q);
    }
  }
  return out;
}

std::optional<hal::JointVector> ArmPlanner::solve_ik(const Vec3& target, const Vec3* approach, double approach_weight,
                                                     const hal::JointVector& seed_q, const PointCollision& collides,
                                                     bool restarts) const {
  ++stats_.ik_calls;
  const int rows = approach ? 6 : 3;
  const auto residual = [&](const hal::JointVector& q, Eigen::Matrix<double, 6, 1>& e) {
    const auto t = model_.forward_kinematics(q);
    const Vec3 p = position(t);
    for (int k = 0; k < 3; ++k) e[k] = target[k] - p[k];
    if (approach) {
      const Vec3 z = tool_axis(t);
      for (int k = 0; k < 3; ++k) e[3 + k] = approach_weight * ((*approach)[k] - z[k]);
    }
  };
  const auto clamp_limits = [&](hal::JointVector& q) {
    for (int j = 0; j < hal::kArmJoints; ++j) q[j] = std::clamp(q[j], model_.joints[j].lower, model_.joints[j].upper);
  };
  const auto descend = [&](hal::JointVector q) -> std::optional<hal::JointVector> {
    clamp_limits(q);
    Eigen::Matrix<double, 6, 1> e, e2;
    for (int it = 0; it < kIkIterations; ++it) {
      residual(q, e);
      const double pos_err = e.head<3>().norm();
      if (pos_err < 0.5 * cfg_.ik_tolerance && (!approach || e.tail<3>().norm() < 1e-3)) break;
      Eigen::MatrixXd jac(rows, hal::kArmJoints);
      for (int j = 0; j < hal::kArmJoints; ++j) {
        hal::JointVector qh = q;
        qh[j] += kFdStep;
        residual(qh, e2);
        jac.col(j) = -(e2.head(rows) - e.head(rows)) / kFdStep;  // d(pose)/dq
      }
      const Eigen::MatrixXd jjt = jac * jac.transpose() + kDamping * kDamping * Eigen::MatrixXd::Identity(rows, rows);
      Eigen::VectorXd dq = jac.transpose() * jjt.ldlt().solve(e.head(rows));
      const double m = dq.cwiseAbs().maxCoeff();
      if (m > kMaxIkStep) dq *= kMaxIkStep / m;
      for (int j = 0; j < hal::kArmJoints; ++j) q[j] += dq[j];
      clamp_limits(q);
    }
    residual(q, e);
    if (e.head<3>().norm() > cfg_.ik_tolerance) return std::nullopt;
    if (!state_valid(q, collides)) return std::nullopt;
    return q;
  };

  if (auto q = descend(seed_q)) return q;
  if (restarts) {
    std::mt19937 rng(cfg_.seed);
    for (int r = 0; r < cfg_.ik_restarts; ++r) {
      hal::JointVector q0;
      for (int j = 0; j < hal::kArmJoints; ++j) {
        const double lo = std::max(model_.joints[j].lower, -M_PI), hi = std::min(model_.joints[j].upper, M_PI);
        q0[j] = std::uniform_real_distribution<double>(lo, hi)(rng);
      }
      if (auto q = descend(q0)) return q;
    }
  }
  ++stats_.ik_failures;
  return std::nullopt;
}

std::optional<hal::JointVector> ArmPlanner::inverse_kinematics(double x, double y, double z,
                                                               const hal::JointVector& seed_q,
                                                               const PointCollision& collides) const {
  return solve_ik({x, y, z}, nullptr, 0.0, seed_q, collides, true);
}

std::optional<hal::JointVector> ArmPlanner::inverse_kinematics(double x, double y, double z, const Vec3& approach,
                                                               const hal::JointVector& seed_q,
                                                               const PointCollision& collides) const {
  const double n = std::sqrt(approach[0] * approach[0] + approach[1] * approach[1] + approach[2] * approach[2]);
  if (n < 1e-9) return inverse_kinematics(x, y, z, seed_q, collides);
  const Vec3 dir{approach[0] / n, approach[1] / n, approach[2] / n};
  if (auto q = solve_ik({x, y, z}, &dir, 0.3, seed_q, collides, true)) return q;
  return inverse_kinematics(x, y, z, seed_q, collides);
}

std::optional<std::vector<hal::JointVector>> ArmPlanner::plan(const hal::JointVector& from, const hal::JointVector& to,
                                                              const PointCollision& collides) const {
  ++stats_.plans;
  if (!state_valid(from, collides) || !state_valid(to, collides)) {
    ++stats_.plan_failures;
    return std::nullopt;
  }
  if (motion_valid(from, to, collides)) {
    ++stats_.direct_plans;
    stats_.last_raw_waypoints = stats_.last_waypoints = 2;
    return std::vector<hal::JointVector>{from, to};
  }
  seed_ompl_once(cfg_.seed);
  auto space = std::make_shared<ob::RealVectorStateSpace>(hal::kArmJoints);
  ob::RealVectorBounds bounds(hal::kArmJoints);
  for (int j = 0; j < hal::kArmJoints; ++j) {
    bounds.setLow(j, model_.joints[j].lower);
    bounds.setHigh(j, model_.joints[j].upper);
  }
  space->setBounds(bounds);
  const unsigned seed = cfg_.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(s, seed); });
  og::SimpleSetup ss(space);
  const auto to_joints = [](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    hal::JointVector q;
    for (int j = 0; j < hal::kArmJoints; ++j) q[j] = v->values[j];
    return q;
  };
  ss.setStateValidityChecker([&](const ob::State* s) { return state_valid(to_joints(s), collides); });
  ss.getSpaceInformation()->setStateValidityCheckingResolution(cfg_.motion_resolution / space->getMaximumExtent());
  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int j = 0; j < hal::kArmJoints; ++j) {
    start[j] = from[j];
    goal[j] = to[j];
  }
  ss.setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<og::RRTConnect>(ss.getSpaceInformation());
  planner->setRange(kPlannerRange);
  ss.setPlanner(planner);
  const ob::PlannerStatus status = ss.solve(cfg_.timeout_s);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    ++stats_.plan_failures;
    return std::nullopt;
  }
  std::vector<hal::JointVector> raw;
  for (const ob::State* s : ss.getSolutionPath().getStates()) raw.push_back(to_joints(s));
  raw.front() = from;
  raw.back() = to;
  stats_.last_raw_waypoints = raw.size();
  // Deterministic shortcutting: from each kept state, jump to the farthest
  // state reachable by a valid straight joint motion.
  std::vector<hal::JointVector> out{raw.front()};
  size_t anchor = 0;
  while (anchor + 1 < raw.size()) {
    size_t next = anchor + 1;
    for (size_t j = raw.size() - 1; j > anchor + 1; --j)
      if (motion_valid(raw[anchor], raw[j], collides)) {
        next = j;
        break;
      }
    out.push_back(raw[next]);
    anchor = next;
  }
  stats_.last_waypoints = out.size();
  return out;
}

std::string ArmPlanner::status() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "arm planner: %zu IK (%zu failed), %zu plans (%zu direct, %zu failed), last %zu -> %zu",
                stats_.ik_calls, stats_.ik_failures, stats_.plans, stats_.direct_plans, stats_.plan_failures,
                stats_.last_raw_waypoints, stats_.last_waypoints);
  return buf;
}

std::optional<std::vector<hal::JointVector>> ArmPlanner::straight_line(const hal::JointVector& from, double dx,
                                                                       double dy, double dz, int steps,
                                                                       const PointCollision& collides) const {
  if (steps < 1 || !state_valid(from, collides)) return std::nullopt;
  const auto t0 = model_.forward_kinematics(from);
  const Vec3 p0 = position(t0), axis = tool_axis(t0);
  std::vector<hal::JointVector> out{from};
  for (int i = 1; i <= steps; ++i) {
    const double s = double(i) / steps;
    const Vec3 target{p0[0] + s * dx, p0[1] + s * dy, p0[2] + s * dz};
    // Keep the tool's orientation, from the previous waypoint only (no
    // restarts: a jump to another IK branch would leave the line).
    auto q = solve_ik(target, &axis, 0.3, out.back(), collides, false);
    if (!q) q = solve_ik(target, nullptr, 0.0, out.back(), collides, false);
    if (!q) return std::nullopt;
    for (int j = 0; j < hal::kArmJoints; ++j)
      if (std::abs((*q)[j] - out.back()[j]) > kLineJointJump) return std::nullopt;
    if (!motion_valid(out.back(), *q, collides)) return std::nullopt;
    out.push_back(*q);
  }
  return out;
}

}  // namespace dvlc::onboard
