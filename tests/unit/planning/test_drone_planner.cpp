// The drone planner flies a simulated point mass from A to B around a wall
// corner: no occupied cell entered, speed and acceleration within limits, goal
// reached; the same run twice gives the same track.
#include <gtest/gtest.h>

#include <cmath>

#include "onboard/planning/astar.hpp"
#include "onboard/planning/drone_trajectory_planner.hpp"
#include "onboard/planning/local_planner.hpp"
#include "onboard/planning/uniform_bspline.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

GridMap wall_map() {
  GridSpec spec;
  spec.resolution = 0.1;
  spec.width = 120;
  spec.height = 100;
  GridMap m(spec);
  for (auto& c : m.cells()) c = Cell::Free;
  for (int y = 0; y < 60; ++y)
    for (int x = 50; x < 52; ++x) m.set({x, y}, Cell::Occupied);  // wall x in [5.0, 5.2], y in [0, 6]
  for (int x = 0; x < spec.width; ++x) {
    m.set({x, 0}, Cell::Occupied);
    m.set({x, spec.height - 1}, Cell::Occupied);
  }
  return m;
}

double clearance(const GridMap& m, hal::Vec2 p) {
  double best = 1e9;
  for (int y = 0; y < m.height(); ++y)
    for (int x = 0; x < m.width(); ++x)
      if (m.at({x, y}) == Cell::Occupied) {
        const auto c = m.to_world({x, y});
        best = std::min(best, std::hypot(c.x - p.x, c.y - p.y));
      }
  return best;
}

struct Flight {
  std::vector<hal::Vec2> track;
  double max_speed = 0, max_accel = 0, time = 0, min_clearance = 1e9;
  bool done = false;
  DroneTrajectoryStats stats;
};

Flight fly(const LocalPlannerConfig& cfg, hal::Vec2 a, hal::Vec2 b) {
  const GridMap m = wall_map();
  AstarConfig ac;
  ac.inflation_radius = cfg.radius + 0.2;
  Astar astar(ac);
  const auto route = astar.plan(m, a, b);
  EXPECT_TRUE(route);
  Flight f;
  if (!route) return f;
  DroneTrajectoryPlanner planner(cfg);
  planner.set_path(shortcut_path(m, route->points, ac.inflation_radius));
  hal::Pose pose{a.x, a.y, 1.0, 0};
  hal::Vec2 vel{0, 0};
  const double dt = 0.05;
  for (int k = 0; k < 1200 && !f.done; ++k) {
    const double t = k * dt;
    const auto c = planner.step(m, pose, vel, t);
    EXPECT_FALSE(c.blocked) << "t=" << t;
    f.done = c.done;
    const hal::Vec2 nv{c.vx, c.vy};
    f.max_speed = std::max(f.max_speed, std::hypot(nv.x, nv.y));
    f.max_accel = std::max(f.max_accel, std::hypot(nv.x - vel.x, nv.y - vel.y) / dt);
    vel = nv;
    pose.x += vel.x * dt;
    pose.y += vel.y * dt;
    f.track.push_back({pose.x, pose.y});
    EXPECT_NE(m.at_world(pose.x, pose.y), Cell::Occupied);
    f.min_clearance = std::min(f.min_clearance, clearance(m, {pose.x, pose.y}));
    f.time = t;
  }
  f.stats = planner.stats();
  return f;
}

}  // namespace

TEST(UniformBspline, StartPointsReproduceState) {
  const auto s = UniformBspline::start_points({1, 2}, {0.5, -0.3}, {0.2, 0.4}, 0.3);
  UniformBspline b({s[0], s[1], s[2], {2, 2}}, 0.3);
  EXPECT_NEAR(b.position(0).x, 1, 1e-12);
  EXPECT_NEAR(b.position(0).y, 2, 1e-12);
  EXPECT_NEAR(b.velocity(0).x, 0.5, 1e-12);
  EXPECT_NEAR(b.velocity(0).y, -0.3, 1e-12);
  EXPECT_NEAR(b.acceleration(0).x, 0.2, 1e-12);
  EXPECT_NEAR(b.acceleration(0).y, 0.4, 1e-12);
  // Velocity is the derivative of position.
  const double t = 0.17, h = 1e-6;
  EXPECT_NEAR((b.position(t + h).x - b.position(t - h).x) / (2 * h), b.velocity(t).x, 1e-6);
  EXPECT_NEAR((b.velocity(t + h).y - b.velocity(t - h).y) / (2 * h), b.acceleration(t).y, 1e-5);
}

TEST(DronePlanner, FliesAroundWallCornerWithinLimits) {
  LocalPlannerConfig cfg;
  cfg.max_speed = 1.5;
  cfg.max_accel = 1.5;
  cfg.radius = 0.3;
  const Flight f = fly(cfg, {2.5, 2.0}, {8.0, 2.0});
  EXPECT_TRUE(f.done);
  ASSERT_FALSE(f.track.empty());
  EXPECT_LT(std::hypot(f.track.back().x - 8.0, f.track.back().y - 2.0), cfg.goal_tolerance + 0.05);
  EXPECT_LE(f.max_speed, cfg.max_speed + 1e-6);
  EXPECT_LE(f.max_accel, cfg.max_accel * 1.01);
  EXPECT_GT(f.min_clearance, cfg.radius);
  EXPECT_LT(f.time, 25.0);
  EXPECT_GT(f.stats.replans, 3u);
  // Mostly the optimised trajectory, not the fallback.
  EXPECT_LT(f.stats.fallback_steps, f.stats.steps / 10);
  std::printf("flight: %.1f s, max speed %.2f, max accel %.2f, min clearance %.2f, replans %zu, fallback %zu/%zu\n",
              f.time, f.max_speed, f.max_accel, f.min_clearance, f.stats.replans, f.stats.fallback_steps,
              f.stats.steps);
}

TEST(DronePlanner, Deterministic) {
  LocalPlannerConfig cfg;
  const Flight a = fly(cfg, {2.5, 2.0}, {8.0, 2.0});
  const Flight b = fly(cfg, {2.5, 2.0}, {8.0, 2.0});
  ASSERT_EQ(a.track.size(), b.track.size());
  for (size_t i = 0; i < a.track.size(); ++i) {
    EXPECT_EQ(a.track[i].x, b.track[i].x);
    EXPECT_EQ(a.track[i].y, b.track[i].y);
  }
}

TEST(DronePlanner, BlockedWhenRouteIsWalledOff) {
  GridMap m = wall_map();
  for (int y = 0; y < m.height(); ++y) m.set({80, y}, Cell::Occupied);  // a full wall at x = 8.0
  LocalPlannerConfig cfg;
  DroneTrajectoryPlanner planner(cfg);
  planner.set_path({{7.0, 8.0}, {9.5, 8.0}});
  hal::Pose pose{7.0, 8.0, 1.0, 0};
  bool blocked = false;
  for (int k = 0; k < 40 && !blocked; ++k) {
    const auto c = planner.step(m, pose, {0, 0}, k * 0.05);
    blocked = c.blocked;
  }
  EXPECT_TRUE(blocked);
}

TEST(DronePlanner, NewObstacleOnTrajectoryIsAvoided) {
  GridSpec spec;
  spec.resolution = 0.1;
  spec.width = 140;
  spec.height = 80;
  GridMap m(spec);
  for (auto& c : m.cells()) c = Cell::Free;
  LocalPlannerConfig cfg;
  cfg.max_speed = 1.5;
  cfg.max_accel = 1.5;
  DroneTrajectoryPlanner planner(cfg);
  planner.set_path({{1.0, 4.0}, {13.0, 4.0}});
  hal::Pose pose{1.0, 4.0, 1.0, 0};
  hal::Vec2 vel{0, 0};
  const double dt = 0.05;
  bool appeared = false, done = false, blocked = false;
  double min_clear = 1e9;
  for (int k = 0; k < 600 && !done && !blocked; ++k) {
    if (!appeared && pose.x > 3.0) {  // a 0.4 m box appears on the route at x = 7
      for (int y = 38; y < 42; ++y)
        for (int x = 68; x < 72; ++x) m.set({x, y}, Cell::Occupied);
      appeared = true;
    }
    const auto c = planner.step(m, pose, vel, k * dt);
    done = c.done;
    blocked = c.blocked;
    EXPECT_LE(std::hypot(c.vx, c.vy), cfg.max_speed + 1e-6);
    EXPECT_LE(std::hypot(c.vx - vel.x, c.vy - vel.y) / dt, cfg.max_accel * 1.01);
    vel = {c.vx, c.vy};
    pose.x += vel.x * dt;
    pose.y += vel.y * dt;
    if (appeared) min_clear = std::min(min_clear, clearance(m, {pose.x, pose.y}));
  }
  EXPECT_TRUE(done);  // around the box by a local detour
  EXPECT_FALSE(blocked);
  EXPECT_GT(min_clear, cfg.radius);
  std::printf("new obstacle: %s, min clearance %.2f, replans %zu, failures %zu\n", done ? "avoided" : "blocked",
              min_clear, planner.stats().replans, planner.stats().optimisation_failures);
}
