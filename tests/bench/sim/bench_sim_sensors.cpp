// One LiDAR scan (16 x 1800 rays) and one four-camera render (4 x 320 x 240)
// in the home scenario, on one core. Targets: scan < 2 ms, render < 5 ms.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "sim_hal/sensors/camera_sim.hpp"
#include "sim_hal/sensors/lidar_sim.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/world.hpp"

using namespace dvlc;
using namespace dvlc::sim;

namespace {
World& home() {
  static World* w = [] {
    const auto path = resolve_scenario("home");
    if (!path) {
      std::fprintf(stderr, "bench: scenario home not found\n");
      std::exit(1);
    }
    const auto r = load_scenario_file(*path);
    if (!r.ok()) {
      std::fprintf(stderr, "%s", r.error_text().c_str());
      std::exit(1);
    }
    return new World(r.scenario);
  }();
  return *w;
}

// Poses across the house: the robot starts plus a walk along the corridor.
std::vector<hal::Pose> poses(double z) {
  std::vector<hal::Pose> p;
  for (const auto& r : home().scenario().robots) p.push_back({r.x, r.y, z, r.yaw});
  for (double x = 2; x < 23; x += 3) p.push_back({x, 8.0, z, x * 0.7});
  return p;
}
}  // namespace

static void BM_LidarScan16x1800(benchmark::State& state) {
  LidarParams params;
  params.dropout_rate = 0.01;
  LidarSim lidar(home(), params, 1);
  const auto ps = poses(1.5);
  hal::LidarScan scan;
  size_t i = 0, points = 0;
  for (auto _ : state) {
    lidar.scan_into(ps[i++ % ps.size()], {}, scan);
    points += scan.points.size();
    benchmark::DoNotOptimize(scan.points.data());
  }
  state.counters["points/scan"] = static_cast<double>(points) / state.iterations();
}
BENCHMARK(BM_LidarScan16x1800)->Unit(benchmark::kMillisecond);

static void BM_FourCameraRender320x240(benchmark::State& state) {
  CameraSim cam(home());
  const auto rig = CameraSim::standard_rig(0.0);
  const auto ps = poses(1.5);
  hal::Image img[4];
  InstanceImage ids[4];
  size_t i = 0;
  for (auto _ : state) {
    const hal::Pose& p = ps[i++ % ps.size()];
    for (int c = 0; c < 4; ++c) cam.render(p, rig[c], img[c], &ids[c]);
    benchmark::DoNotOptimize(img[3].rgb.data());
  }
}
BENCHMARK(BM_FourCameraRender320x240)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
