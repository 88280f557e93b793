// The differential-drive follower drives a unicycle model along an L-shaped
// route to the goal, and reports blocked when an obstacle sits on the route.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/planning/astar.hpp"
#include "onboard/planning/base_path_follower.hpp"
#include "onboard/planning/local_planner.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

GridMap free_map() {
  GridSpec spec;
  spec.resolution = 0.1;
  spec.width = 100;
  spec.height = 100;
  GridMap m(spec);
  for (auto& c : m.cells()) c = Cell::Free;
  return m;
}

struct Unicycle {
  hal::Pose pose;
  double v = 0;
  void integrate(double v_cmd, double omega, double dt) {
    v = v_cmd;
    pose.yaw += omega * dt;
    pose.x += v * std::cos(pose.yaw) * dt;
    pose.y += v * std::sin(pose.yaw) * dt;
  }
  hal::Vec2 velocity() const { return {v * std::cos(pose.yaw), v * std::sin(pose.yaw)}; }
};

double dist_to_polyline(hal::Vec2 p, const std::vector<hal::Vec2>& l) {
  double best = 1e9;
  for (size_t i = 0; i + 1 < l.size(); ++i) {
    const double lx = l[i + 1].x - l[i].x, ly = l[i + 1].y - l[i].y;
    double u = ((p.x - l[i].x) * lx + (p.y - l[i].y) * ly) / (lx * lx + ly * ly);
    u = std::clamp(u, 0.0, 1.0);
    best = std::min(best, std::hypot(l[i].x + u * lx - p.x, l[i].y + u * ly - p.y));
  }
  return best;
}

}  // namespace

TEST(BaseFollower, DrivesLShapedPathToGoal) {
  const GridMap m = free_map();
  LocalPlannerConfig cfg;
  cfg.max_speed = 0.8;
  cfg.max_accel = 1.0;
  cfg.max_yaw_rate = 1.5;
  auto f = make_base_follower(cfg);
  const std::vector<hal::Vec2> path{{1, 1}, {6, 1}, {6, 7}};
  f->set_path(path);
  Unicycle u;
  u.pose = {1, 1, 0, M_PI / 2};  // facing away from the first leg: turns in place first
  const double dt = 0.05;
  bool done = false;
  double max_dev = 0, last_v = 0;
  int t = 0;
  for (; t < 2000 && !done; ++t) {
    const auto c = f->step(m, u.pose, u.velocity(), t * dt);
    ASSERT_FALSE(c.blocked);
    done = c.done;
    EXPECT_LE(c.v, cfg.max_speed + 1e-9);
    EXPECT_GE(c.v, -1e-9);
    EXPECT_LE(std::abs(c.omega), cfg.max_yaw_rate + 1e-9);
    EXPECT_LE(std::abs(c.v - last_v), cfg.max_accel * dt + 1e-9);
    last_v = c.v;
    u.integrate(c.v, c.omega, dt);
    max_dev = std::max(max_dev, dist_to_polyline({u.pose.x, u.pose.y}, path));
  }
  EXPECT_TRUE(done);
  EXPECT_LT(std::hypot(u.pose.x - 6, u.pose.y - 7), cfg.goal_tolerance + 0.05);
  EXPECT_LT(max_dev, 0.5);  // the corner is cut by at most the pursuit lookahead
  EXPECT_LT(t * dt, 30.0);
}

TEST(BaseFollower, ReportsBlockedWhenObstacleOnPath) {
  GridMap m = free_map();
  for (int y = 8; y <= 12; ++y)
    for (int x = 40; x <= 42; ++x) m.set({x, y}, Cell::Occupied);  // a box at (4.0-4.3, 0.8-1.3)
  LocalPlannerConfig cfg;
  cfg.max_speed = 0.8;
  cfg.max_accel = 1.0;
  auto f = make_base_follower(cfg);
  f->set_path({{1, 1}, {6, 1}, {6, 7}});
  Unicycle u;
  u.pose = {1, 1, 0, 0};
  const double dt = 0.05;
  bool blocked = false;
  for (int t = 0; t < 400 && !blocked; ++t) {
    const auto c = f->step(m, u.pose, u.velocity(), t * dt);
    blocked = c.blocked;
    if (blocked) {
      EXPECT_EQ(c.v, 0.0);
      EXPECT_FALSE(c.done);
    }
    u.integrate(c.v, c.omega, dt);
    // Never drives into the box.
    ASSERT_LT(u.pose.x, 4.0 - cfg.radius);
  }
  EXPECT_TRUE(blocked);
  EXPECT_GT(u.pose.x, 2.0);  // it drove until the obstacle was near
}

TEST(BaseFollower, EmptyPathIsDone) {
  auto f = make_base_follower(LocalPlannerConfig{});
  const auto c = f->step(free_map(), hal::Pose{}, {}, 0.0);
  EXPECT_TRUE(c.done);
  EXPECT_EQ(c.v, 0.0);
}

TEST(BaseFollower, FollowsAstarRouteThroughDoorwayWithoutFalseBlocks) {
  // Two rooms joined by a 1 m doorway in a wall at x = 5.
  GridMap m = free_map();
  for (int y = 0; y < 100; ++y)
    if (y < 45 || y >= 55) {
      m.set({50, y}, Cell::Occupied);
      m.set({51, y}, Cell::Occupied);
    }
  AstarConfig ac;  // inflation 0.35 > body radius 0.3
  Astar astar(ac);
  const auto route = astar.plan(m, {2.0, 8.0}, {8.0, 1.5});
  ASSERT_TRUE(route);
  LocalPlannerConfig cfg;
  cfg.max_speed = 0.8;
  cfg.max_accel = 1.0;
  auto f = make_base_follower(cfg);
  f->set_path(shortcut_path(m, route->points, ac.inflation_radius));
  Unicycle u;
  u.pose = {2.0, 8.0, 0, 0};
  bool done = false;
  for (int t = 0; t < 3000 && !done; ++t) {
    const auto c = f->step(m, u.pose, u.velocity(), t * 0.05);
    ASSERT_FALSE(c.blocked) << "at " << u.pose.x << "," << u.pose.y;
    done = c.done;
    u.integrate(c.v, c.omega, 0.05);
    ASSERT_NE(m.at_world(u.pose.x, u.pose.y), Cell::Occupied);
  }
  EXPECT_TRUE(done);
}

// A base left closer to a wall end than its radius (after pulling a door
// open beside it) drives off along a route leading away once it has been
// blocked for a second: with the full radius every step counted as blocked
// and it stood there for good. Moving closer to the wall stays blocked.
TEST(BaseFollower, LeavesAWallItStandsTooCloseTo) {
  GridMap m = free_map();
  for (int x = 0; x < 100; ++x) m.cells()[m.index({x, 50})] = Cell::Occupied;  // wall along y = 5.05
  LocalPlannerConfig cfg;
  cfg.radius = 0.35;
  auto f = make_base_follower(cfg);
  const hal::Pose near_wall{5.05, 4.80, 0, -M_PI / 2};  // 0.25 m from the wall cells, facing away
  f->set_path({{5.05, 4.80}, {5.05, 2.0}});
  // Blocked at first (an approach stops where the full radius says), then,
  // blocked for about a second, it may leave.
  EXPECT_TRUE(f->step(m, near_wall, {}, 0.0).blocked);
  VelocityCommand away;
  for (int i = 1; i <= 15 && (away = f->step(m, near_wall, {}, 0.1 * i)).blocked; ++i) {
  }
  EXPECT_FALSE(away.blocked);
  EXPECT_GT(away.v, 0.0);
  auto g = make_base_follower(cfg);
  g->set_path({{5.05, 4.80}, {5.05, 4.90}, {2.0, 4.90}});  // along the wall, closer to it
  for (int i = 0; i <= 20; ++i) EXPECT_TRUE(g->step(m, {5.05, 4.80, 0, M_PI / 2}, {}, 0.1 * i).blocked) << i;
}

// Through a doorway and at once sideways between the wall and a table (a
// 0.9 m gap, a 0.35 m body on a route planned 0.38 m clear): a base a few cm
// off that route sees the straight line to its pursuit point graze the jamb.
// Blocked for about a second, it pursues a nearer point of the route and gets through; before,
// every step was blocked (seen in a generated home: a manipulator stood at a
// doorway for minutes and its door job timed out).
TEST(BaseFollower, ACornerJustPastADoorwayIsNotABlock) {
  GridMap m = free_map();
  for (int x = 0; x < 100; ++x)
    if (x < 40 || x > 51) m.set({x, 50}, Cell::Occupied);  // wall y = 5.0-5.1, doorway x = 4.0-5.2
  for (int y = 60; y <= 69; ++y)
    for (int x = 33; x <= 50; ++x) m.set({x, y}, Cell::Occupied);  // a table x = 3.3-5.1, y = 6.0-7.0
  AstarConfig ac;
  ac.inflation_radius = 0.38;
  Astar astar(ac);
  const auto route = astar.plan(m, {4.6, 4.0}, {2.0, 5.55});
  ASSERT_TRUE(route);
  LocalPlannerConfig cfg;
  cfg.radius = 0.35;
  cfg.max_speed = 0.6;
  cfg.max_accel = 1.0;
  auto f = make_base_follower(cfg);
  f->set_path(route->points);
  Unicycle u;
  u.pose = {4.42, 4.3, 0, M_PI / 2};  // off the route, towards the west jamb
  bool done = false;
  int blocked = 0;
  for (int t = 0; t < 1200 && !done; ++t) {
    const auto c = f->step(m, u.pose, u.velocity(), t * 0.05);
    blocked += c.blocked;
    done = c.done;
    u.integrate(c.v, c.omega, 0.05);
    ASSERT_NE(m.at_world(u.pose.x, u.pose.y), Cell::Occupied);
  }
  EXPECT_TRUE(done) << "stopped at " << u.pose.x << "," << u.pose.y << " after " << blocked << " blocked steps";
  EXPECT_LT(blocked, 40) << "blocked about a second at a time (kEscapeAfterBlockedSteps), then on the nearer point";
}
