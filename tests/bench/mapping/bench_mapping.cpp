// Mapping and exploration costs on a synthetic 24 x 16 m house at 0.1 m:
// scan insertion (fresh map and steady state), map fusion, room
// segmentation, geometric and frontier candidates, the mini-map.
#include <benchmark/benchmark.h>

#include "onboard/exploration/geometric_candidates.hpp"
#include "onboard/mapping/minimap_renderer.hpp"
#include "onboard/mapping/occupancy_mapper.hpp"
#include "onboard/mapping/room_segmentation.hpp"
#include "tests/unit/mapping/synthetic_maps.hpp"

namespace dvlc::onboard {
namespace {

const GridMap& truth() {
  static const GridMap g = testing::house_truth();
  return g;
}
const GridMap& partial() {
  static const GridMap g = testing::house_partial();
  return g;
}
const hal::Pose kPose{12.05, 8.05, 0.5, 0.3};
const hal::LidarScan& scan() {
  static const hal::LidarScan s = testing::ring_scan(truth(), kPose);  // 16 x 1800
  return s;
}

void BM_InsertScanFresh(benchmark::State& st) {
  MapperConfig cfg;
  cfg.point_stride = static_cast<int>(st.range(0));
  for (auto _ : st) {
    st.PauseTiming();
    auto m = std::make_unique<OccupancyMapper>(truth().spec(), cfg);
    st.ResumeTiming();
    m->insert_scan(scan(), kPose);
    benchmark::DoNotOptimize(m->grid().cells().data());
    st.PauseTiming();
    m.reset();
    st.ResumeTiming();
  }
  st.counters["points"] = static_cast<double>(scan().points.size());
}
BENCHMARK(BM_InsertScanFresh)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_InsertScanSteady(benchmark::State& st) {
  MapperConfig cfg;
  cfg.point_stride = static_cast<int>(st.range(0));
  OccupancyMapper m(truth().spec(), cfg);
  // The robot moves a little between scans; the map is mostly known.
  std::vector<hal::Pose> poses;
  std::vector<hal::LidarScan> scans;
  for (int k = 0; k < 8; ++k) {
    poses.push_back({11.0 + 0.3 * k, 6.0 + 0.5 * k, 0.5, 0.2 * k});
    scans.push_back(testing::ring_scan(truth(), poses.back()));
  }
  for (size_t k = 0; k < poses.size(); ++k) m.insert_scan(scans[k], poses[k]);
  for (int pass = 0; pass < 4; ++pass)
    for (size_t k = 0; k < poses.size(); ++k) m.insert_scan(scans[k], poses[k]);
  const uint64_t updates0 = m.stats().voxel_updates;
  size_t k = 0;
  for (auto _ : st) {
    m.insert_scan(scans[k], poses[k]);
    k = (k + 1) % poses.size();
  }
  st.counters["mem_MB"] = static_cast<double>(m.memory_bytes()) / 1e6;
  st.counters["updates/scan"] =
      static_cast<double>(m.stats().voxel_updates - updates0) / static_cast<double>(st.iterations());
}
BENCHMARK(BM_InsertScanSteady)->Arg(1)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

void BM_FuseDelta(benchmark::State& st) {
  OccupancyMapper a(truth().spec(), MapperConfig{});
  a.insert_scan(scan(), kPose);
  const MapDeltaMsg d = a.take_delta();
  OccupancyMapper b(truth().spec(), MapperConfig{});
  for (auto _ : st) b.fuse(d);
  st.counters["cells"] = d.cell_count;
  st.counters["bytes"] = static_cast<double>(d.rle.size());
}
BENCHMARK(BM_FuseDelta)->Unit(benchmark::kMicrosecond);

void BM_SegmentRooms(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(segment_rooms(partial(), RoomSegConfig{}));
}
BENCHMARK(BM_SegmentRooms)->Unit(benchmark::kMicrosecond);

void BM_GeometricCandidates(benchmark::State& st) {
  const RoomSegmentation seg = segment_rooms(partial(), RoomSegConfig{});
  size_t n = 0;
  for (auto _ : st) {
    auto k = extract_geometric_candidates(partial(), seg, CandidateConfig{});
    n = k.size();
    benchmark::DoNotOptimize(k);
  }
  st.counters["candidates"] = static_cast<double>(n);
}
BENCHMARK(BM_GeometricCandidates)->Unit(benchmark::kMicrosecond);

void BM_FrontierCandidates(benchmark::State& st) {
  for (auto _ : st) benchmark::DoNotOptimize(frontier_candidates(partial(), CandidateConfig{}));
}
BENCHMARK(BM_FrontierCandidates)->Unit(benchmark::kMicrosecond);

void BM_MinimapRender(benchmark::State& st) {
  const RoomSegmentation seg = segment_rooms(partial(), RoomSegConfig{});
  const auto k = extract_geometric_candidates(partial(), seg, CandidateConfig{});
  MinimapInput in;
  in.map = &partial();
  in.rooms = &seg;
  for (const Candidate& c : k) in.candidates.push_back({c.id, c.position});
  in.self = {12, 8};
  in.self_target = hal::Vec2{16.5, 6.5};
  in.teammates = {{1, {4, 4}, hal::Vec2{4, 12}}, {2, {12, 12}, std::nullopt}};
  const MinimapRenderer r;
  for (auto _ : st) benchmark::DoNotOptimize(r.render(in));
}
BENCHMARK(BM_MinimapRender)->Unit(benchmark::kMicrosecond);

// The mapping share of one decision cycle: fuse a teammate's delta, segment,
// candidates, mini-map (A* is the planner's and benchmarked there).
void BM_MappingCycle(benchmark::State& st) {
  OccupancyMapper a(truth().spec(), MapperConfig{});
  a.insert_scan(scan(), kPose);
  const MapDeltaMsg d = a.take_delta();
  GridMap map = partial();
  const MinimapRenderer r;
  for (auto _ : st) {
    for (const auto& [i, v] : decode_delta(d))
      if (map.cells()[i] == Cell::Unknown) map.cells()[i] = v;
    const RoomSegmentation seg = segment_rooms(map, RoomSegConfig{});
    const auto k = extract_geometric_candidates(map, seg, CandidateConfig{});
    MinimapInput in;
    in.map = &map;
    in.rooms = &seg;
    for (const Candidate& c : k) in.candidates.push_back({c.id, c.position});
    in.self = {12, 8};
    benchmark::DoNotOptimize(r.render(in));
  }
}
BENCHMARK(BM_MappingCycle)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dvlc::onboard

BENCHMARK_MAIN();
