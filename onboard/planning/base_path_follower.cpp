#include "onboard/planning/base_path_follower.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "onboard/planning/distance_field.hpp"

namespace dvlc::onboard {
namespace {

constexpr double kDefaultDt = 0.1;  // s, assumed for the first step
constexpr double kMaxDt = 0.5;      // s, longer gaps are clipped
constexpr double kNearestPursuitM = 0.1;  // the nearest pursuit point tried when the chord is blocked
constexpr int kEscapeAfterBlockedSteps = 10;  // about 1 s of control steps

double wrap_angle(double a) { return std::remainder(a, 2.0 * M_PI); }

}  // namespace

void BasePathFollower::set_path(const std::vector<hal::Vec2>& path) { route_.set(path); }

void BasePathFollower::clear() {
  route_.clear();
  has_last_ = false;
  last_v_ = 0;
  blocked_streak_ = 0;
}

bool BasePathFollower::way_blocked(const GridMap& map, hal::Vec2 p, hal::Vec2 target, double check_dist) const {
  const double step = 0.5 * map.resolution();
  // A base blocked for a while that already stands closer to a mapped
  // obstacle than its radius (the cells are coarse: the body itself is clear,
  // or it would not be there; e.g. right beside a door leaf it has just
  // pulled open) may move wherever it gets no closer than it is now; with
  // the full radius every way out would count as blocked and it would never
  // leave. Only then: an approach (to a cup on a table) still stops where
  // the full radius says.
  double r = cfg_.radius;
  if (blocked_streak_ >= kEscapeAfterBlockedSteps) {
    const double here = clearance_within(map, p, cfg_.radius);
    if (here < cfg_.radius) r = std::max(0.0, here - 0.5 * map.resolution());
  }
  const double s0 = route_.progress(), s1 = std::min(route_.length(), s0 + check_dist);
  for (double s = s0; s <= s1 + 1e-9; s += step)
    if (occupied_near(map, route_.at(s), r)) return true;
  const double len = std::hypot(target.x - p.x, target.y - p.y);
  const double l = std::min(len, check_dist);
  for (double s = 0; s <= l + 1e-9 && len > 1e-9; s += step) {
    const hal::Vec2 q{p.x + (target.x - p.x) * s / len, p.y + (target.y - p.y) * s / len};
    if (occupied_near(map, q, r)) return true;
  }
  return false;
}

VelocityCommand BasePathFollower::step(const GridMap& map, const hal::Pose& pose, hal::Vec2 velocity, double t_s) {
  ++stats_.steps;
  const double dt = has_last_ ? std::clamp(t_s - last_t_, 0.0, kMaxDt) : kDefaultDt;
  has_last_ = true;
  last_t_ = t_s;
  VelocityCommand cmd;
  const hal::Vec2 p{pose.x, pose.y};
  if (route_.empty()) {
    cmd.done = true;
    last_v_ = 0;
    return cmd;
  }
  const hal::Vec2 goal = route_.goal();
  const double d_goal = std::hypot(goal.x - p.x, goal.y - p.y);
  if (d_goal < cfg_.goal_tolerance) {
    // Arrived: brake within the acceleration limit, no more turning.
    cmd.done = true;
    last_v_ = std::max(0.0, last_v_ - cfg_.max_accel * dt);
    cmd.v = last_v_;
    return cmd;
  }
  route_.update(p);
  const double lookahead = std::clamp(0.5 + 0.6 * std::abs(last_v_), 0.5, 1.2);
  hal::Vec2 target = route_.at(route_.progress() + lookahead);
  if (route_.remaining() < lookahead) target = goal;

  // Way ahead: what the base covers while braking, plus a margin.
  const double brake = last_v_ * last_v_ / (2.0 * cfg_.max_accel);
  const double check = std::max(0.8, brake + cfg_.radius + 0.3);
  bool blocked = way_blocked(map, p, target, check);
  bool nearer_pursuit = false;
  // The route is clear but the straight line to the pursuit point cuts a
  // corner (a base a few cm off a route that clears a door jamb by 3 cm, the
  // route turning just past it): pursue a nearer point of the route, which
  // brings the base back onto it (seen: a base at a doorway blocked for
  // minutes, the pursuit chord grazing the jamb).
  // Only once blocked for a while, as for the escape radius below: a block
  // that a replan clears at once is left to the replan.
  for (const double shorter : {0.5 * lookahead, 0.25 * lookahead, kNearestPursuitM}) {
    if (!blocked || blocked_streak_ < kEscapeAfterBlockedSteps) break;
    if (route_.remaining() < shorter) continue;
    const hal::Vec2 nearer = route_.at(route_.progress() + shorter);
    if (!way_blocked(map, p, nearer, check)) {
      blocked = false;
      target = nearer;
      nearer_pursuit = true;
    }
  }
  if (blocked) {
    ++stats_.blocked_steps;
    ++blocked_streak_;
    cmd.blocked = true;
    // Stop; the caller replans the route.
    last_v_ = 0;
    return cmd;
  }

  if (!nearer_pursuit) blocked_streak_ = 0;  // still on the nearer point: the streak stands
  const double err = wrap_angle(std::atan2(target.y - p.y, target.x - p.x) - pose.yaw);
  double v = 0, omega = 0;
  if (std::abs(err) > kTurnInPlaceAngle) {
    ++stats_.turn_in_place_steps;
    omega = std::clamp(2.0 * err, -cfg_.max_yaw_rate, cfg_.max_yaw_rate);
  } else {
    const double dist = std::max(1e-6, std::hypot(target.x - p.x, target.y - p.y));
    const double curvature = 2.0 * std::sin(err) / dist;
    v = std::min({cfg_.max_speed, std::sqrt(2.0 * 0.8 * cfg_.max_accel * d_goal),
                  cfg_.max_speed * std::max(0.2, std::cos(err))});
    omega = v * curvature;
    if (std::abs(omega) > cfg_.max_yaw_rate) {
      v = cfg_.max_yaw_rate / std::abs(curvature);
      omega = std::copysign(cfg_.max_yaw_rate, omega);
    }
  }
  v = std::clamp(v, last_v_ - cfg_.max_accel * dt, last_v_ + cfg_.max_accel * dt);
  if (v > 1e-9 && std::abs(err) <= kTurnInPlaceAngle) {
    const double dist = std::max(1e-6, std::hypot(target.x - p.x, target.y - p.y));
    omega = std::clamp(v * 2.0 * std::sin(err) / dist, -cfg_.max_yaw_rate, cfg_.max_yaw_rate);
  }
  last_v_ = v;
  cmd.v = v;
  cmd.omega = omega;
  return cmd;
}

std::string BasePathFollower::status() const {
  char buf[128];
  std::snprintf(buf, sizeof buf, "base follower: %zu steps, %zu blocked, %zu turning in place", stats_.steps,
                stats_.blocked_steps, stats_.turn_in_place_steps);
  return buf;
}

std::unique_ptr<LocalPlanner> make_base_follower(const LocalPlannerConfig& cfg) {
  return std::make_unique<BasePathFollower>(cfg);
}

}  // namespace dvlc::onboard
