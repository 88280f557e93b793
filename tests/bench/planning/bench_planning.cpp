// A* on a 240 x 160 house-like grid (24 m x 16 m at 0.1 m), the drone
// planner's B-spline optimisation on the same map, and an arm plan.
#include <benchmark/benchmark.h>

#include <cmath>

#include "onboard/planning/arm_planner.hpp"
#include "onboard/planning/astar.hpp"
#include "onboard/planning/drone_trajectory_planner.hpp"

using namespace dvlc;
using namespace dvlc::onboard;

namespace {

void wall(GridMap& m, double x0, double y0, double x1, double y1) {
  const double len = std::hypot(x1 - x0, y1 - y0);
  for (double s = 0; s <= len; s += 0.02) {
    const double x = x0 + (x1 - x0) * s / len, y = y0 + (y1 - y0) * s / len;
    for (double d = -0.075; d <= 0.075; d += 0.05) {
      const bool vertical = std::abs(x1 - x0) < 1e-9;
      m.set(m.to_cell(vertical ? x + d : x, vertical ? y : y + d), Cell::Occupied);
    }
  }
}

// The home of DESIGN.md, roughly: outer walls, a garage, rooms off a hall,
// doorways 1 m wide; everything else is free.
GridMap house() {
  GridSpec spec;
  spec.resolution = 0.1;
  spec.width = 240;
  spec.height = 160;
  GridMap m(spec);
  for (auto& c : m.cells()) c = Cell::Free;
  wall(m, 0, 0, 24, 0);
  wall(m, 24, 0, 24, 16);
  wall(m, 24, 16, 0, 16);
  wall(m, 0, 16, 0, 0);
  wall(m, 8, 0, 8, 6.2);  // garage, door 6.2-7.2
  wall(m, 8, 7.2, 8, 16);
  wall(m, 8, 8, 3, 8);  // garage / laundry, door 2-3
  wall(m, 2, 8, 0, 8);
  wall(m, 16, 0, 16, 4);  // kitchen, door 4-5
  wall(m, 16, 5, 16, 9);
  wall(m, 8.1, 9, 12, 9);  // hall / living, door 12-13
  wall(m, 13, 9, 24, 9);
  wall(m, 16, 9, 16, 12);  // bedrooms, door 12-13
  wall(m, 16, 13, 16, 16);
  return m;
}

void BM_AstarHouse(benchmark::State& state) {
  const GridMap m = house();
  Astar astar(AstarConfig{});
  size_t expansions = 0;
  double length = 0;
  for (auto _ : state) {
    const auto p = astar.plan(m, {20.0, 14.0}, {3.0, 4.0});
    benchmark::DoNotOptimize(p);
    expansions = astar.last_expansions();
    length = p ? p->length : -1;
  }
  state.counters["expansions"] = static_cast<double>(expansions);
  state.counters["path_m"] = length;
}
BENCHMARK(BM_AstarHouse)->Unit(benchmark::kMillisecond);

struct FlightState {
  hal::Pose pose;
  hal::Vec2 velocity;
  double t = 0;
  size_t replans = 0;
  bool done = false;
};

// Flies the point mass along the house route with the drone planner for at
// most t_end seconds.
FlightState fly(const GridMap& m, DroneTrajectoryPlanner& planner, double t_end) {
  FlightState s;
  s.pose = {20.0, 14.0, 1.0, 0.0};
  const double dt = 0.05;
  for (int k = 0; k * dt < t_end && !s.done; ++k) {
    s.t = k * dt;
    const auto c = planner.step(m, s.pose, s.velocity, s.t);
    s.done = c.done;
    s.velocity = {c.vx, c.vy};
    s.pose.x += c.vx * dt;
    s.pose.y += c.vy * dt;
  }
  s.replans = planner.stats().replans;
  return s;
}

std::vector<hal::Vec2> house_route(const GridMap& m) {
  Astar astar(AstarConfig{});
  return shortcut_path(m, astar.plan(m, {20.0, 14.0}, {3.0, 4.0})->points, 0.35);
}

// One replan mid-flight, approaching the hall door.
void BM_DroneReplan(benchmark::State& state) {
  const GridMap m = house();
  DroneTrajectoryPlanner planner(LocalPlannerConfig{});
  planner.set_path(house_route(m));
  const FlightState s = fly(m, planner, 5.5);
  int ok = 0, n = 0;
  for (auto _ : state) {
    ok += planner.replan(m, {s.pose.x, s.pose.y}, s.velocity, s.t);
    ++n;
  }
  state.counters["control_points"] = planner.stats().last_control_points;
  state.counters["iterations"] = planner.stats().last_iterations;
  state.counters["success_rate"] = n ? double(ok) / n : 0;
}
BENCHMARK(BM_DroneReplan)->Unit(benchmark::kMillisecond);

// The whole 21 m flight (every step, replans every 0.5 s).
void BM_DroneFlight(benchmark::State& state) {
  const GridMap m = house();
  const auto route = house_route(m);
  FlightState s;
  size_t detours = 0;
  for (auto _ : state) {
    DroneTrajectoryPlanner planner(LocalPlannerConfig{});
    planner.set_path(route);
    s = fly(m, planner, 60.0);
    detours = planner.stats().local_detours;
  }
  state.counters["sim_s"] = s.t;
  state.counters["replans"] = static_cast<double>(s.replans);
  state.counters["done"] = s.done;
  state.counters["detours"] = static_cast<double>(detours);
}
BENCHMARK(BM_DroneFlight)->Unit(benchmark::kMillisecond);

void BM_ArmPlanAroundBox(benchmark::State& state) {
  const auto model = hal::ArmModel::default_manipulator();
  const auto col = [](double x, double y, double z) {
    if (z < 0.02) return true;
    if (std::abs(x) < 0.35 && std::abs(y) < 0.3 && z < 0.44) return true;
    return x > 0.22 && x < 0.58 && y > -0.58 && y < -0.22 && z > 0.67 && z < 1.23;
  };
  const hal::JointVector a{M_PI, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
  const hal::JointVector b{M_PI / 2, -M_PI / 2, M_PI / 2, -M_PI / 2, -M_PI / 2, 0};
  ArmPlanner planner(model, ArmPlanConfig{});
  for (auto _ : state) benchmark::DoNotOptimize(planner.plan(a, b, col));
  state.counters["waypoints"] = static_cast<double>(planner.stats().last_waypoints);
}
BENCHMARK(BM_ArmPlanAroundBox)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
