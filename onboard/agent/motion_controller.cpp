#include "onboard/agent/motion_controller.hpp"

#include <algorithm>
#include <cmath>

#include "onboard/agent/agent_events.hpp"

namespace dvlc::onboard {

namespace {
constexpr double kReplanPeriodS = 2.0;
constexpr double kStuckWindowS = 12.0;  // no progress for this long: failed
constexpr double kStuckDistance = 0.4;
constexpr double kEscapeAlignRad = 0.5;  // a base turns until its front or back is this close to the way out

double wrap(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}
double dist(hal::Vec2 a, hal::Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

AstarConfig tight_config(const AgentConfig& cfg) {
  AstarConfig a = cfg.astar;
  a.inflation_radius = std::min(cfg.astar.inflation_radius, cfg.local.radius + 0.03);
  return a;
}
}  // namespace

MotionController::MotionController(const AgentConfig& cfg, hal::RobotHal& hal)
    : cfg_(cfg),
      hal_(hal),
      astar_(cfg.astar),
      tight_cfg_(tight_config(cfg)),
      astar_tight_(tight_cfg_),
      stall_(cfg.local.radius) {
  local_ = hal.flight ? make_drone_planner(cfg.local) : make_base_follower(cfg.local);
}

std::optional<double> MotionController::route_length(const GridMap& map, hal::Vec2 from, hal::Vec2 to) {
  auto p = astar_.plan(map, from, to);
  if (!p && tight_cfg_.inflation_radius < cfg_.astar.inflation_radius) p = astar_tight_.plan(map, from, to);
  if (!p) return std::nullopt;
  return p->length;
}

bool MotionController::replan(const GridMap& map, const hal::Pose& pose) {
  ++stats_.plans;
  auto path = astar_.plan(map, {pose.x, pose.y}, *goal_);
  const Astar* planner = &astar_;
  if ((!path || path->points.empty()) && tight_cfg_.inflation_radius < cfg_.astar.inflation_radius) {
    path = astar_tight_.plan(map, {pose.x, pose.y}, *goal_);
    planner = &astar_tight_;
    if (path && !path->points.empty()) ++stats_.tight_plans;
  }
  if (!path || path->points.empty()) {
    ++stats_.plan_failures;
    return false;
  }
  local_->set_path(planner->shortcut(map, path->points));  // shortcut_path at the planner's radius
  return true;
}

bool MotionController::go_to(const GridMap& map, const hal::Pose& pose, hal::Vec2 goal, double tolerance) {
  if (!cfg_.geofence.contains(goal)) {
    stop();
    status_ = MotionStatus::Failed;
    return false;
  }
  goal_ = goal;
  tolerance_ = tolerance;
  blocked_count_ = 0;
  stuck_since_ = -1;
  if (!replan(map, pose)) {
    trace(cfg_.self.id, last_t_, "go_to (%.1f, %.1f): no route from (%.1f, %.1f)", goal.x, goal.y, pose.x, pose.y);
    trace_map_window(cfg_.self.id, map, {pose.x, pose.y}, 2.0);
    stop();
    status_ = MotionStatus::Failed;
    return false;
  }
  trace(cfg_.self.id, last_t_, "go_to (%.1f, %.1f) from (%.1f, %.1f)", goal.x, goal.y, pose.x, pose.y);
  last_plan_t_ = last_t_;
  status_ = MotionStatus::Moving;
  return true;
}

void MotionController::stop() {
  goal_.reset();
  commanded_ = {};
  stall_.reset();
  back_off_until_ = -1;
  local_->clear();
  if (hal_.flight) hal_.flight->hover();
  if (hal_.base) hal_.base->stop();
  if (status_ == MotionStatus::Moving) status_ = MotionStatus::Idle;
}

void MotionController::creep(const hal::Pose& pose, double v) {
  VelocityCommand c;
  c.v = v;
  command(c, pose);
}

// Every motion command goes out here: the limits of the robot's YAML
// (limits.max_speed, max_yaw_rate -> cfg_.local) and its geofence hold below
// every planner and decision.
void MotionController::command(const VelocityCommand& c, const hal::Pose& pose) {
  const double vmax = cfg_.local.max_speed;
  if (hal_.flight) {
    double vx = c.vx * speed_factor_, vy = c.vy * speed_factor_;
    if (const double n = std::hypot(vx, vy); n > vmax) vx *= vmax / n, vy *= vmax / n;
    // The geofence holds below every planner: never fly out of it.
    const double lookahead = 0.5;
    if (!cfg_.geofence.contains({pose.x + vx * lookahead, pose.y + vy * lookahead})) vx = vy = 0;
    hal_.flight->command(vx, vy, 0.0, 0.0);
    commanded_ = {vx, vy};
  } else if (hal_.base) {
    double v = std::clamp(c.v * speed_factor_, -vmax, vmax);
    const double omega = std::clamp(c.omega * speed_factor_, -cfg_.local.max_yaw_rate, cfg_.local.max_yaw_rate);
    const hal::Vec2 ahead{pose.x + std::cos(pose.yaw) * v * 0.5, pose.y + std::sin(pose.yaw) * v * 0.5};
    if (!cfg_.geofence.contains(ahead)) v = 0;
    hal_.base->command(v, omega);
    commanded_ = {v * std::cos(pose.yaw), v * std::sin(pose.yaw)};
  }
}

// Away from the obstacles within 1 m: a blocked body first backs off, then
// the planner tries again from a pose it can leave.
VelocityCommand MotionController::escape(const GridMap& map, const hal::Pose& pose) const {
  const double r = 1.0, res = map.resolution();
  const auto c0 = map.to_cell(pose.x, pose.y);
  const int n = static_cast<int>(std::ceil(r / res));
  double ex = 0, ey = 0;
  for (int dy = -n; dy <= n; ++dy)
    for (int dx = -n; dx <= n; ++dx) {
      const CellIndex c{c0.x + dx, c0.y + dy};
      if (map.at(c) != Cell::Occupied) continue;
      const auto w = map.to_world(c);
      const double vx = pose.x - w.x, vy = pose.y - w.y, d2 = vx * vx + vy * vy;
      if (d2 < 1e-6 || d2 > r * r) continue;
      ex += vx / d2;
      ey += vy / d2;
    }
  VelocityCommand v;
  const double norm = std::hypot(ex, ey);
  if (norm < 1e-9) return v;
  const double speed = std::min(0.4, cfg_.local.max_speed);
  v.vx = speed * ex / norm;
  v.vy = speed * ey / norm;
  // A ground base drives only along its heading: it turns in place (a round
  // body can) until its front or its back points the way out, then drives
  // or reverses that way. Driving along a heading across the way out would
  // run it along the wall it is wedged against (seen: a base stuck for
  // minutes at a doorway's corner).
  const double out = std::atan2(ey, ex);
  const double ahead = wrap(out - pose.yaw), behind = wrap(out + M_PI - pose.yaw);
  const bool forward = std::fabs(ahead) <= std::fabs(behind);
  const double err = forward ? ahead : behind;
  if (std::fabs(err) > kEscapeAlignRad) {
    v.omega = std::clamp(2.0 * err, -cfg_.local.max_yaw_rate, cfg_.local.max_yaw_rate);
    return v;
  }
  v.v = forward ? 0.15 : -0.15;
  return v;
}

// An occupied cell within touching distance of the body, in the half-plane
// of `dir` (unit)?
bool MotionController::mapped_obstacle_towards(const GridMap& map, const hal::Pose& pose, hal::Vec2 dir) const {
  const double reach = cfg_.local.radius + 1.5 * map.resolution();
  const CellIndex lo = map.to_cell(pose.x - reach, pose.y - reach), hi = map.to_cell(pose.x + reach, pose.y + reach);
  for (int y = lo.y; y <= hi.y; ++y)
    for (int x = lo.x; x <= hi.x; ++x) {
      if (map.at({x, y}) != Cell::Occupied) continue;
      const hal::Vec2 w = map.to_world({x, y});
      const double dx = w.x - pose.x, dy = w.y - pose.y;
      if (dx * dx + dy * dy <= reach * reach && dx * dir.x + dy * dir.y > 0) return true;
    }
  return false;
}

// Straight away from the last contact, slowly (a base reverses or drives on,
// whichever points away from it), before the planner tries again.
void MotionController::back_off(const hal::Pose& pose) {
  VelocityCommand c;
  c.vx = 0.25 * away_.x;
  c.vy = 0.25 * away_.y;
  c.v = std::cos(pose.yaw) * away_.x + std::sin(pose.yaw) * away_.y < 0 ? -0.15 : 0.15;
  command(c, pose);
}

bool MotionController::face(const hal::Pose& pose, double yaw, double tolerance) {
  commanded_ = {};  // turning in place: nothing to stall against
  const double e = wrap(yaw - pose.yaw);
  if (std::fabs(e) < tolerance) {
    if (hal_.base) hal_.base->command(0, 0);
    return true;
  }
  if (hal_.base) hal_.base->command(0, std::clamp(2.0 * e, -cfg_.local.max_yaw_rate, cfg_.local.max_yaw_rate));
  return hal_.flight != nullptr;  // a drone needs no heading: its cameras see all around
}

MotionStatus MotionController::update(const GridMap& map, const hal::Pose& pose, double t_s) {
  if (last_t_ >= 0 && t_s > last_t_) {
    const double dt = t_s - last_t_;
    velocity_ = {(pose.x - last_pose_.x) / dt, (pose.y - last_pose_.y) / dt};
    stats_.distance_m += std::hypot(pose.x - last_pose_.x, pose.y - last_pose_.y);
  }
  last_t_ = t_s;
  last_pose_ = pose;
  if (status_ != MotionStatus::Moving || !goal_) return status_;
  if (speed_factor_ <= 0.0) {
    // Held: no command but zero, and the stuck and replan clocks wait too.
    if (hal_.flight) hal_.flight->hover();
    if (hal_.base) hal_.base->command(0, 0);
    commanded_ = {};
    stuck_since_ = t_s;
    stuck_ref_ = {pose.x, pose.y};
    return status_;
  }

  if (dist({pose.x, pose.y}, *goal_) <= tolerance_) {
    stop();
    status_ = MotionStatus::Arrived;
    return status_;
  }
  if (const auto contact = stall_.feed(t_s, {pose.x, pose.y}, commanded_)) {
    ++stats_.stalls;
    const double n = std::max(1e-9, dist(*contact, {pose.x, pose.y}));
    away_ = {(pose.x - contact->x) / n, (pose.y - contact->y) / n};
    back_off_until_ = t_s + 0.6;
    // A mapped obstacle within touching distance on that side explains the
    // stall (the grid rounds a wall end by up to half a cell): backing off is
    // enough. Nothing mapped there: something the LiDAR does not see, which
    // goes on the map where the body pushed.
    const bool explained = mapped_obstacle_towards(map, pose, {-away_.x, -away_.y});
    trace(cfg_.self.id, t_s, "stalled at (%.1f, %.1f) pushing towards (%.2f, %.2f)%s", pose.x, pose.y, contact->x,
          contact->y, explained ? ": a mapped obstacle" : ": unmapped, marked");
    if (!explained) contacts_.push_back(*contact);
  }
  if (t_s < back_off_until_) {
    back_off(pose);
    last_plan_t_ = -1e9;  // a new route, with the contact on the map, once clear
    return status_;
  }
  if (stuck_since_ < 0 || dist({pose.x, pose.y}, stuck_ref_) > kStuckDistance) {
    stuck_since_ = t_s;
    stuck_ref_ = {pose.x, pose.y};
  } else if (t_s - stuck_since_ > kStuckWindowS) {
    trace(cfg_.self.id, t_s, "stuck at (%.1f, %.1f) going to (%.1f, %.1f)", pose.x, pose.y, goal_->x, goal_->y);
    stop();
    status_ = MotionStatus::Failed;
    return status_;
  }
  if (t_s - last_plan_t_ > kReplanPeriodS) {
    last_plan_t_ = t_s;
    if (!replan(map, pose)) {
      trace(cfg_.self.id, t_s, "replan failed at (%.1f, %.1f) to (%.1f, %.1f)", pose.x, pose.y, goal_->x, goal_->y);
      stop();
      status_ = MotionStatus::Failed;
      return status_;
    }
  }
  VelocityCommand c = local_->step(map, pose, velocity_, t_s);
  if (c.done) {
    trace(cfg_.self.id, t_s, "planner done at (%.1f, %.1f), goal (%.1f, %.1f)", pose.x, pose.y, goal_->x, goal_->y);
    stop();
    status_ = dist({pose.x, pose.y}, *goal_) <= tolerance_ + 0.3 ? MotionStatus::Arrived : MotionStatus::Failed;
    return status_;
  }
  if (c.blocked) {
    ++stats_.blocked;
    command(escape(map, pose), pose);
    trace(cfg_.self.id, t_s, "blocked at (%.1f, %.1f)", pose.x, pose.y);
    if (++blocked_count_ > 30) {
      stop();
      status_ = MotionStatus::Failed;
      return status_;
    }
    last_plan_t_ = -1e9;  // replan next step
    return status_;
  }
  blocked_count_ = 0;
  command(c, pose);
  return status_;
}

}  // namespace dvlc::onboard
