// The decision-cycle compute time of one robot in `home`, on one core:
//   map fusion    one LiDAR sweep into the octree and its 2D projection, plus
//                 the teammate's map delta since the last cycle
//   candidates    room segmentation (with descriptions), geometric candidates,
//                 frontier candidates, fusion with the teammate's, the
//                 expected-coverage filter
//   mini-map      the 640x480 image of the exploration prompt
//   A*            the route to the chosen candidate
// timed as one cycle. The state is realistic: two drones explore the home
// scenario's world (simulated LiDAR, the mission's 16 x 900 sweep at 4 Hz),
// each mapping its own sweeps and choosing the candidate of highest expected
// coverage away from the other's goal; the timed robot fuses its teammate's
// deltas. Only cycles that offer candidates count (as in the agent); when the
// house is explored the flight starts again from the scenario's starts.
// Times are the thread's CPU time (one core; the machine may be shared) and
// the wall time is printed alongside. The allocator is set up as `dvlc run`
// sets it (tools/runner/allocator_tuning.hpp): large buffers are reused from
// the heap instead of faulting in fresh pages. Prints p50 and p99 (target: p99 <
// 10 ms) and each part's.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>
#include <ctime>
#include <sys/resource.h>
#include <memory>
#include <stdexcept>

#include "onboard/exploration/geometric_candidates.hpp"
#include "onboard/mapping/minimap_renderer.hpp"
#include "onboard/mapping/occupancy_mapper.hpp"
#include "onboard/mapping/room_segmentation.hpp"
#include "onboard/planning/astar.hpp"
#include "sim_hal/sensors/lidar_sim.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/world.hpp"
#include "tools/runner/allocator_tuning.hpp"

namespace dvlc {
namespace {

using Clock = std::chrono::steady_clock;
using onboard::Candidate;

constexpr double kAltitude = 1.5;
constexpr double kSpeed = 1.0;          // m/s along the route
constexpr double kScanPeriod = 0.25;    // 4 Hz
constexpr double kCyclePeriod = 2.0;    // sim seconds between decisions
constexpr double kCoverageRadius = 4.0; // as the agent
constexpr int kCycles = 500;

// CPU time of this thread (ms).
double cpu_ms() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec / 1e6;
}
double ms_since(double t0) { return cpu_ms() - t0; }

struct Robot {
  Robot(const sim::World& w, const onboard::GridSpec& g, const onboard::MapperConfig& mc, sim::LidarParams lp,
        uint64_t seed, hal::Pose start)
      : lidar(w, lp, seed), mapper(g, mc), astar(onboard::AstarConfig{}), pose(start) {}
  sim::LidarSim lidar;
  onboard::OccupancyMapper mapper;
  onboard::Astar astar;
  hal::Pose pose;
  std::vector<hal::Vec2> route;
  size_t next = 0;
  std::optional<hal::Vec2> goal;
  std::vector<Candidate> candidates;
  std::vector<hal::Vec2> visited;
  hal::LidarScan scan;

  void sense(double t) {
    lidar.scan_into(pose, hal::from_seconds(t), scan);
  }
  // Follows the route for `d` metres.
  void move(double d) {
    while (d > 0 && next < route.size()) {
      const double dx = route[next].x - pose.x, dy = route[next].y - pose.y, n = std::hypot(dx, dy);
      if (n <= d) {
        pose.x = route[next].x;
        pose.y = route[next].y;
        ++next;
        d -= n;
      } else {
        pose.x += dx / n * d;
        pose.y += dy / n * d;
        pose.yaw = std::atan2(dy, dx);
        d = 0;
      }
    }
  }
  bool arrived() const { return next >= route.size(); }
};

struct CycleParts {
  double fusion = 0, candidates = 0, segmentation = 0, minimap = 0, astar = 0, total = 0, wall = 0;
  bool offered = false;  // candidates were offered
};

// One decision cycle of robot `me`; `mate` supplies the fused delta and goal.
// The route planned is taken when the robot has arrived (or has none).
CycleParts decide(Robot& me, Robot& mate, const onboard::CandidateConfig& cc, const onboard::RoomSegConfig& rc,
                  bool timed_scan) {
  const bool adopt = me.arrived();
  CycleParts p;
  const auto w0 = Clock::now();
  const double t0 = cpu_ms();
  if (timed_scan) me.mapper.insert_scan(me.scan, me.pose);
  me.mapper.fuse(mate.mapper.take_delta());
  p.fusion = ms_since(t0);

  const double t1 = cpu_ms();
  const onboard::GridMap& map = me.mapper.grid();
  auto rooms = onboard::segment_rooms(map, rc);
  onboard::attach_descriptions(map, rooms, {});
  p.segmentation = ms_since(t1);  // part of `candidates`
  auto local = onboard::extract_geometric_candidates(map, rooms, cc);
  auto all = onboard::fuse_candidates(std::move(local), mate.candidates, cc.tau_dist);
  auto usable = [&](const Candidate& c) {
    if (map.at_world(c.position.x, c.position.y) == onboard::Cell::Occupied) return false;
    for (const auto& v : me.visited)
      if (std::hypot(v.x - c.position.x, v.y - c.position.y) < 1.0) return false;
    return onboard::expected_coverage(map, c.position, kCoverageRadius) >= 1.0;
  };
  std::vector<Candidate> kept;
  for (auto& c : all)
    if (usable(c)) kept.push_back(c);
  if (kept.size() < 3)
    for (auto& f : onboard::frontier_candidates(map, cc))
      if (usable(f)) kept.push_back(f);
  for (size_t i = 0; i < kept.size(); ++i) kept[i].id = static_cast<int>(i);
  me.candidates = kept;
  p.offered = !kept.empty();
  p.candidates = ms_since(t1);

  // The choice itself is the reasoner's (not timed): highest expected
  // coverage, away from the teammate's goal.
  const Candidate* best = nullptr;
  double best_cov = -1;
  for (const auto& c : kept) {
    if (mate.goal && std::hypot(mate.goal->x - c.position.x, mate.goal->y - c.position.y) < 1.6) continue;
    const double cov = onboard::expected_coverage(map, c.position, kCoverageRadius);
    if (cov > best_cov) {
      best_cov = cov;
      best = &c;
    }
  }

  rusage ru0{}; getrusage(RUSAGE_SELF, &ru0);
  const double t2 = cpu_ms();
  onboard::MinimapInput in;
  in.map = &map;
  in.rooms = &rooms;
  for (const auto& c : kept) in.candidates.push_back({c.id, c.position});
  in.self = {me.pose.x, me.pose.y};
  if (best) in.self_target = best->position;
  in.teammates.push_back({1, {mate.pose.x, mate.pose.y}, mate.goal});
  auto img = onboard::MinimapRenderer{}.render(in);
  benchmark::DoNotOptimize(img.rgb.data());
  p.minimap = ms_since(t2);
  { rusage ru1{}; getrusage(RUSAGE_SELF, &ru1); if (p.minimap > 1.5) std::printf("mm %.3f faults %ld brkfaults? %p\n", p.minimap, ru1.ru_minflt - ru0.ru_minflt, (void*)img.rgb.data()); }

  const double t3 = cpu_ms();
  if (best) {
    auto path = me.astar.plan(map, {me.pose.x, me.pose.y}, best->position);
    if (adopt) me.visited.push_back(best->position);
    if (path && adopt) {
      me.route = path->points;
      me.next = 0;
      me.goal = best->position;
    }
  }
  p.astar = ms_since(t3);
  p.total = ms_since(t0);
  p.wall = std::chrono::duration<double, std::milli>(Clock::now() - w0).count();
  return p;
}

double pct(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * v.size()))];
}

void BM_DecisionCycleHome(benchmark::State& st) {
  cv::setNumThreads(1);  // one core
  tools::tune_allocator_for_missions();  // the allocator of `dvlc run`
  const auto path = sim::resolve_scenario("home");
  if (!path) throw std::runtime_error("scenario home not found (run from the source tree)");
  auto lr = sim::load_scenario_file(*path);
  if (!lr.ok()) throw std::runtime_error(lr.error_text());
  const sim::Scenario& sc = lr.scenario;
  sim::World world(sc, {});

  onboard::GridSpec g;  // as the mission runner: the site plus a 2 m margin
  g.resolution = 0.1;
  g.origin_x = g.origin_y = -2.0;
  g.width = static_cast<int>(std::ceil((sc.size.x + 4.0) / g.resolution));
  g.height = static_cast<int>(std::ceil((sc.size.y + 4.0) / g.resolution));
  onboard::MapperConfig mc;
  mc.voxel = g.resolution;
  mc.min_z = std::max(0.3, kAltitude - 0.4);
  mc.max_z = kAltitude + 0.3;
  sim::LidarParams lp;
  lp.columns = 900;
  lp.dropout_rate = 0.01;
  const onboard::CandidateConfig cc;
  const onboard::RoomSegConfig rc;
  auto start = [&](size_t i) {
    const auto& r = sc.robots.at(std::min(i, sc.robots.size() - 1));
    return hal::Pose{r.x, r.y, kAltitude, r.yaw};
  };
  std::unique_ptr<Robot> a, b;
  uint64_t flights = 0;
  auto restart = [&] {
    ++flights;
    a = std::make_unique<Robot>(world, g, mc, lp, 10 + 2 * flights, start(0));
    b = std::make_unique<Robot>(world, g, mc, lp, 11 + 2 * flights, start(1));
  };
  restart();

  std::vector<CycleParts> samples;
  double t = 0;
  for (auto _ : st) {
    CycleParts p;
    for (int empty = 0; !p.offered;) {
      // Fly for one decision period, mapping every sweep but the cycle's own.
      const int scans = static_cast<int>(kCyclePeriod / kScanPeriod);
      for (int k = 0; k < scans; ++k) {
        t += kScanPeriod;
        a->move(kSpeed * kScanPeriod);
        b->move(kSpeed * kScanPeriod);
        a->sense(t);
        b->sense(t);
        b->mapper.insert_scan(b->scan, b->pose);
        if (k + 1 < scans) a->mapper.insert_scan(a->scan, a->pose);
      }
      if (b->arrived()) decide(*b, *a, cc, rc, false);
      p = decide(*a, *b, cc, rc, true);
      if (!p.offered && ++empty >= 3) {
        restart();
        empty = 0;
      }
    }
    samples.push_back(p);
    st.SetIterationTime(p.total / 1e3);
  }
  std::vector<double> tot, fus, can, seg, mm, as, wall;
  for (const auto& p : samples) {
    tot.push_back(p.total);
    wall.push_back(p.wall);
    fus.push_back(p.fusion);
    can.push_back(p.candidates);
    seg.push_back(p.segmentation);
    mm.push_back(p.minimap);
    as.push_back(p.astar);
  }
  st.counters["p50_ms"] = pct(tot, 0.5);
  st.counters["p99_ms"] = pct(tot, 0.99);
  size_t known = 0;
  for (auto c : a->mapper.grid().cells()) known += c != onboard::Cell::Unknown;
  st.counters["known_m2"] = static_cast<double>(known) * g.resolution * g.resolution;
  std::printf("decision cycle in home, one core (thread CPU time), %zu cycles over %.0f sim s, %llu flight(s):\n",
              samples.size(), t, static_cast<unsigned long long>(flights));
  std::printf("  total       p50 %7.3f ms  p99 %7.3f ms  (target p99 < 10 ms)\n", pct(tot, 0.5), pct(tot, 0.99));
  std::printf("  wall clock  p50 %7.3f ms  p99 %7.3f ms\n", pct(wall, 0.5), pct(wall, 0.99));
  std::printf("  map fusion  p50 %7.3f ms  p99 %7.3f ms\n", pct(fus, 0.5), pct(fus, 0.99));
  std::printf("  candidates  p50 %7.3f ms  p99 %7.3f ms  (segmentation, geometric, frontier, fusion)\n",
              pct(can, 0.5), pct(can, 0.99));
  std::printf("   of which segmentation p50 %7.3f ms  p99 %7.3f ms\n", pct(seg, 0.5), pct(seg, 0.99));
  std::printf("  mini-map    p50 %7.3f ms  p99 %7.3f ms\n", pct(mm, 0.5), pct(mm, 0.99));
  std::printf("  A*          p50 %7.3f ms  p99 %7.3f ms\n", pct(as, 0.5), pct(as, 0.99));
  // The slowest cycles, part by part: what the p99 is made of.
  std::vector<const CycleParts*> slow;
  for (const auto& p : samples) slow.push_back(&p);
  std::sort(slow.begin(), slow.end(), [](const CycleParts* x, const CycleParts* y) { return x->total > y->total; });
  std::printf("  slowest cycles (total = fusion + candidates + mini-map + A*):\n");
  for (size_t i = 0; i < std::min<size_t>(8, slow.size()); ++i)
    std::printf("    cycle %3zu: %7.3f ms = %6.3f + %6.3f + %6.3f + %6.3f\n", static_cast<size_t>(slow[i] - samples.data()), slow[i]->total, slow[i]->fusion, slow[i]->candidates,
                slow[i]->minimap, slow[i]->astar);
  std::fflush(stdout);
}
BENCHMARK(BM_DecisionCycleHome)->Iterations(kCycles)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dvlc

BENCHMARK_MAIN();
