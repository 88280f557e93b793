#include "onboard/planning/drone_trajectory_planner.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace dvlc::onboard {
namespace {

constexpr double kDefaultDt = 0.1;  // s, assumed for the first step
constexpr double kMaxDt = 0.5;
constexpr double kMinProfileSpeed = 0.15;  // m/s, so the profile reaches the goal
constexpr double kCheckStep = 0.05;        // s between collision samples
constexpr double kPursuitLookahead = 1.0;  // m

double norm(hal::Vec2 v) { return std::hypot(v.x, v.y); }
hal::Vec2 scaled(hal::Vec2 v, double s) { return {v.x * s, v.y * s}; }
hal::Vec2 clamp_norm(hal::Vec2 v, double max) {
  const double n = norm(v);
  return n > max && n > 0 ? scaled(v, max / n) : v;
}

}  // namespace

namespace {
AstarConfig local_astar_config(const LocalPlannerConfig& cfg) {
  AstarConfig a;
  a.inflation_radius = cfg.radius + 0.15;
  a.unknown_is_free = true;
  a.unknown_cost = 1.0;
  a.max_expansions = 60000;
  return a;
}
}  // namespace

DroneTrajectoryPlanner::DroneTrajectoryPlanner(const LocalPlannerConfig& cfg)
    : cfg_(cfg), local_astar_(local_astar_config(cfg)) {
  opt_cfg_.dt = kKnotInterval;
  opt_cfg_.max_speed = 0.9 * cfg.max_speed;
  opt_cfg_.max_accel = 0.9 * cfg.max_accel;
  opt_cfg_.safe_distance = cfg.radius + 0.15;
}

void DroneTrajectoryPlanner::set_path(const std::vector<hal::Vec2>& path) {
  route_.set(path);
  traj_ok_ = false;
}

void DroneTrajectoryPlanner::clear() {
  route_.clear();
  traj_ok_ = false;
  has_last_ = false;
  last_cmd_ = {};
}

std::vector<hal::Vec2> DroneTrajectoryPlanner::initial_control_points(const GridMap& map, hal::Vec2 p, hal::Vec2 v,
                                                                      hal::Vec2 a, bool& reaches_goal) {
  const double s0 = route_.progress();
  reaches_goal = s0 + kHorizon >= route_.length();
  std::vector<hal::Vec2> local{p};
  // Join the route a little ahead of the projection, so that a drone beside
  // the route does not first head sideways to it.
  const double join = std::min(route_.length(), s0 + std::min(kJoinDistance, route_.remaining()));
  for (const auto& q : route_.slice(join, s0 + kHorizon))
    if (norm({q.x - local.back().x, q.y - local.back().y}) > 1e-6) local.push_back(q);
  bool clear = true;
  {
    PathTracker check;
    check.set(local);
    for (double s = 0; clear && s <= check.length(); s += 0.5 * map.resolution())
      clear = !occupied_near(map, check.at(s), cfg_.radius);
  }
  if (!clear && local.size() >= 2) {
    if (const auto detour = local_astar_.plan(map, p, local.back())) {
      ++stats_.local_detours;
      local = local_astar_.shortcut(map, detour->points);  // at its inflation radius, cfg_.radius + 0.15
    }
  }
  PathTracker ref;
  ref.set(local);
  const double total = ref.length();

  const auto start = UniformBspline::start_points(p, v, a, kKnotInterval);
  std::vector<hal::Vec2> ctrl(start.begin(), start.end());
  const double vc = kCruiseFraction * cfg_.max_speed, ap = kProfileAccelFraction * cfg_.max_accel;
  const hal::Vec2 tan = ref.tangent(0);
  double speed = std::clamp(v.x * tan.x + v.y * tan.y, 0.0, vc), s = 0;
  const int room = kMaxControlPoints - (reaches_goal ? 2 : 0);
  bool at_end = total < 1e-6;
  // Control point j stands for time (j - 1) * dt: q2 (t = dt) is given by the
  // start state, so the profile starts one interval later.
  const auto advance = [&] {
    double next = std::min(vc, speed + ap * kKnotInterval);
    if (reaches_goal)
      next = std::min(next, std::max(kMinProfileSpeed, std::sqrt(2.0 * ap * std::max(0.0, total - s))));
    s = std::min(total, s + 0.5 * (speed + next) * kKnotInterval);
    speed = next;
    if (total - s < 0.03) s = total;
    at_end = s >= total;
  };
  if (!at_end) advance();
  while (!at_end && static_cast<int>(ctrl.size()) < room) {
    advance();
    ctrl.push_back(ref.at(s));
  }
  if (!at_end) reaches_goal = false;
  if (reaches_goal)
    while (ctrl.size() < 6 || !(ctrl[ctrl.size() - 3].x == ctrl.back().x && ctrl[ctrl.size() - 3].y == ctrl.back().y))
      ctrl.push_back(ref.at(total));
  return ctrl;
}

bool DroneTrajectoryPlanner::replan(const GridMap& map, hal::Vec2 p, hal::Vec2 v, double t_s) {
  const hal::Vec2 a =
      traj_ok_ ? clamp_norm(traj_.acceleration(t_s - plan_t_), cfg_.max_accel) : hal::Vec2{};
  bool reaches_goal = false;
  auto ctrl = initial_control_points(map, p, v, a, reaches_goal);
  const double half = kHorizon + kFieldMargin;
  const int cells = static_cast<int>(std::ceil(2 * half / map.resolution()));
  field_.build_window(map, map.to_cell(p.x - half, p.y - half), cells, cells, false);

  const int fixed_back = reaches_goal ? 3 : 0;
  stats_.last_control_points = static_cast<int>(ctrl.size());
  stats_.last_iterations = 0;
  if (static_cast<int>(ctrl.size()) > 3 + fixed_back) {
    const auto res = optimize_bspline(ctrl, 3, fixed_back, field_, opt_cfg_,
                                      reaches_goal ? std::nullopt : std::optional<hal::Vec2>(ctrl.back()));
    stats_.last_iterations = res.iterations;
    if (res.converged) ctrl = res.control_points;
  }
  UniformBspline cand(ctrl, kKnotInterval);
  bool ok = cand.valid();
  for (double tau = 0; ok && tau <= cand.duration() + 1e-9; tau += kCheckStep) {
    const hal::Vec2 q = cand.position(tau);
    if (field_.distance(q.x, q.y) < cfg_.radius) ok = false;
  }
  if (!ok) {
    ++stats_.optimisation_failures;
    traj_ok_ = false;
    return false;
  }
  traj_ = std::move(cand);
  traj_ok_ = true;
  plan_t_ = t_s;
  return true;
}

bool DroneTrajectoryPlanner::trajectory_collides(const GridMap& map, double from_t) const {
  for (double tau = std::max(0.0, from_t); tau <= traj_.duration() + 1e-9; tau += 2 * kCheckStep)
    if (occupied_near(map, traj_.position(tau), cfg_.radius)) return true;
  return false;
}

bool DroneTrajectoryPlanner::route_blocked_ahead(const GridMap& map, double dist) const {
  const double s0 = route_.progress(), s1 = std::min(route_.length(), s0 + dist);
  for (double s = s0; s <= s1 + 1e-9; s += 0.5 * map.resolution())
    if (occupied_near(map, route_.at(s), cfg_.radius)) return true;
  return false;
}

hal::Vec2 DroneTrajectoryPlanner::pure_pursuit(hal::Vec2 p) const {
  const hal::Vec2 target = route_.at(route_.progress() + kPursuitLookahead);
  const hal::Vec2 d{target.x - p.x, target.y - p.y};
  const double n = norm(d);
  if (n < 1e-6) return {};
  const hal::Vec2 g = route_.goal();
  const double speed = std::min(0.6 * cfg_.max_speed, std::sqrt(cfg_.max_accel * norm({g.x - p.x, g.y - p.y})));
  return scaled(d, speed / n);
}

VelocityCommand DroneTrajectoryPlanner::limit(hal::Vec2 desired, double dt) {
  desired = clamp_norm(desired, cfg_.max_speed);
  const hal::Vec2 dv = clamp_norm({desired.x - last_cmd_.x, desired.y - last_cmd_.y}, cfg_.max_accel * dt);
  last_cmd_ = clamp_norm({last_cmd_.x + dv.x, last_cmd_.y + dv.y}, cfg_.max_speed);
  VelocityCommand c;
  c.vx = last_cmd_.x;
  c.vy = last_cmd_.y;
  return c;
}

VelocityCommand DroneTrajectoryPlanner::step(const GridMap& map, const hal::Pose& pose, hal::Vec2 velocity,
                                             double t_s) {
  ++stats_.steps;
  const double dt = has_last_ ? std::clamp(t_s - last_t_, 0.0, kMaxDt) : kDefaultDt;
  if (!has_last_) last_cmd_ = clamp_norm(velocity, cfg_.max_speed);
  has_last_ = true;
  last_t_ = t_s;
  const hal::Vec2 p{pose.x, pose.y};
  if (route_.empty() || norm({route_.goal().x - p.x, route_.goal().y - p.y}) < cfg_.goal_tolerance) {
    VelocityCommand c = limit({}, dt);  // arrived: brake within the limits
    c.done = true;
    return c;
  }
  route_.update(p);
  const bool due = !traj_ok_ || t_s - plan_t_ >= cfg_.replan_period_s || trajectory_collides(map, t_s - plan_t_);
  if (due) {
    ++stats_.replans;
    replan(map, p, last_cmd_, t_s);
  }
  if (traj_ok_) {
    const double tau = t_s - plan_t_;
    const hal::Vec2 rp = traj_.position(tau), rv = traj_.velocity(tau);
    return limit({rv.x + kPositionGain * (rp.x - p.x), rv.y + kPositionGain * (rp.y - p.y)}, dt);
  }
  ++stats_.fallback_steps;
  if (route_blocked_ahead(map, 1.5)) {
    ++stats_.blocked_steps;
    VelocityCommand c = limit({}, dt);
    c.blocked = true;
    return c;
  }
  return limit(pure_pursuit(p), dt);
}

std::string DroneTrajectoryPlanner::status() const {
  char buf[224];
  std::snprintf(buf, sizeof buf,
                "drone planner: %zu steps, %zu replans, %zu failures, %zu fallback, %zu blocked, %zu detours, "
                "last %d points / %d iterations",
                stats_.steps, stats_.replans, stats_.optimisation_failures, stats_.fallback_steps, stats_.blocked_steps,
                stats_.local_detours, stats_.last_control_points, stats_.last_iterations);
  return buf;
}

std::unique_ptr<LocalPlanner> make_drone_planner(const LocalPlannerConfig& cfg) {
  return std::make_unique<DroneTrajectoryPlanner>(cfg);
}

}  // namespace dvlc::onboard
