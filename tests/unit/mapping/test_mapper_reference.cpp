// The fast OccupancyMapper (2D column traversal, leaf access through cached
// octree nodes, bit-mask projection) against the plain OctoMap method it
// replaced: per point the band part of the ray by computeRayKeys, one ray per
// endpoint voxel, occupied winning within a scan, updateNode per voxel, and
// the 2D projection read back from the octree node by node.
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <unordered_set>

#include "onboard/mapping/occupancy_mapper.hpp"
#include "tests/unit/mapping/synthetic_maps.hpp"

namespace dvlc::onboard {
namespace {

class ReferenceMapper {
 public:
  ReferenceMapper(const GridSpec& g, const MapperConfig& c) : g_(g), cfg_(c), tree_(g.resolution) {
    zk0_ = tree_.coordToKey(c.min_z);
    nz_ = std::clamp(tree_.coordToKey(std::max(c.max_z, c.min_z)) - zk0_ + 1, 1, 62);
    z_lo_ = tree_.keyToCoord(zk0_) - g.resolution / 2;
    z_hi_ = tree_.keyToCoord(static_cast<octomap::key_type>(zk0_ + nz_ - 1)) + g.resolution / 2;
  }

  void insert(const hal::LidarScan& scan, const hal::Pose& pose) {
    octomap::KeySet free, occ, ends;
    const double c = std::cos(pose.yaw), s = std::sin(pose.yaw);
    const octomap::point3d origin(static_cast<float>(pose.x), static_cast<float>(pose.y), static_cast<float>(pose.z));
    for (size_t pi = 0; pi < scan.points.size(); pi += static_cast<size_t>(std::max(1, cfg_.point_stride))) {
      const auto& q = scan.points[pi];
      const double range = std::sqrt(double(q.x) * q.x + double(q.y) * q.y + double(q.z) * q.z);
      if (!(range > 1e-3)) continue;
      const bool hit = range <= cfg_.max_range;
      const double f = hit ? 1.0 : cfg_.max_range / range;
      const double wx = pose.x + f * (c * q.x - s * q.y), wy = pose.y + f * (s * q.x + c * q.y), wz = pose.z + f * q.z;
      const octomap::point3d end(static_cast<float>(wx), static_cast<float>(wy), static_cast<float>(wz));
      octomap::OcTreeKey ek;
      if (!tree_.coordToKeyChecked(end, ek)) continue;
      if (on_grid(ek) && !ends.insert(ek).second) continue;
      if (hit && in_band(ek)) occ.insert(ek);
      const double dz = wz - pose.z;
      double t0 = 0, t1 = 1;
      if (std::abs(dz) < 1e-9) {
        if (pose.z < z_lo_ || pose.z > z_hi_) continue;
      } else {
        const double ta = (z_lo_ - pose.z) / dz, tb = (z_hi_ - pose.z) / dz;
        t0 = std::max(0.0, std::min(ta, tb));
        t1 = std::min(1.0, std::max(ta, tb));
        if (t0 >= t1) continue;
      }
      const octomap::point3d d = end - origin;
      octomap::KeyRay ray;
      if (!tree_.computeRayKeys(origin + d * static_cast<float>(t0), origin + d * static_cast<float>(t1), ray)) continue;
      for (const auto& k : ray)
        if (in_band(k) && on_grid(k)) free.insert(k);
      if (!hit && t1 >= 1.0 && in_band(ek) && on_grid(ek)) free.insert(ek);
    }
    for (const auto& k : free)
      if (!occ.count(k)) tree_.updateNode(k, false, true);
    for (const auto& k : occ)
      if (on_grid(k)) tree_.updateNode(k, true, true);
  }

  int levels() const { return nz_; }
  // The band voxels of cell (x, y) as OccupancyMapper::band_column gives them.
  OccupancyMapper::BandColumn band_column(int x, int y) const {
    OccupancyMapper::BandColumn col;
    const hal::Vec2 w = GridMap(g_).to_world({x, y});
    for (int l = 0; l < nz_; ++l) {
      const octomap::OcTreeKey k = tree_.coordToKey(w.x, w.y, tree_.keyToCoord(static_cast<octomap::key_type>(zk0_ + l)));
      if (const auto* n = tree_.search(k)) {
        col.known |= uint64_t{1} << l;
        if (tree_.isNodeOccupied(n)) col.occupied |= uint64_t{1} << l;
      }
    }
    return col;
  }

  // Occupied when a band voxel is occupied, free when one is known.
  GridMap project() const {
    GridMap out(g_);
    for (int y = 0; y < g_.height; ++y)
      for (int x = 0; x < g_.width; ++x) {
        const hal::Vec2 w = out.to_world({x, y});
        Cell v = Cell::Unknown;
        for (int l = 0; l < nz_ && v != Cell::Occupied; ++l) {
          const octomap::OcTreeKey k = tree_.coordToKey(w.x, w.y, tree_.keyToCoord(static_cast<octomap::key_type>(zk0_ + l)));
          if (const auto* n = tree_.search(k)) v = tree_.isNodeOccupied(n) ? Cell::Occupied : Cell::Free;
        }
        out.set({x, y}, v);
      }
    return out;
  }

 private:
  bool in_band(const octomap::OcTreeKey& k) const { return k[2] >= zk0_ && k[2] < zk0_ + nz_; }
  bool on_grid(const octomap::OcTreeKey& k) const {
    const int cx = static_cast<int>(std::floor((tree_.keyToCoord(k[0]) - g_.origin_x) / g_.resolution));
    const int cy = static_cast<int>(std::floor((tree_.keyToCoord(k[1]) - g_.origin_y) / g_.resolution));
    return cx >= 0 && cy >= 0 && cx < g_.width && cy < g_.height;
  }

  GridSpec g_;
  MapperConfig cfg_;
  octomap::OcTree tree_;
  int zk0_ = 0, nz_ = 1;
  double z_lo_ = 0, z_hi_ = 0;
};

// A deterministic stream of numbers in [-1, 1] (xorshift).
class Unit {
 public:
  explicit Unit(uint32_t seed) : x_(seed * 2654435761u + 1) {}
  double next() {
    x_ ^= x_ << 13;
    x_ ^= x_ >> 17;
    x_ ^= x_ << 5;
    return static_cast<double>(x_ % 20001) / 10000.0 - 1.0;
  }

 private:
  uint32_t x_;
};

// Ring scans with a deterministic jitter of a few centimetres (noise-like
// float positions; no two points on a voxel boundary by construction).
hal::LidarScan jittered(hal::LidarScan s, uint32_t seed) {
  Unit u(seed);
  for (auto& p : s.points) {
    p.x += static_cast<float>(u.next() * 0.02);
    p.y += static_cast<float>(u.next() * 0.02);
    p.z += static_cast<float>(u.next() * 0.02);
  }
  return s;
}

// Range noise only, as a spinning LiDAR's: each point moved along its own
// ray, so the rings of a column keep one horizontal direction (the mapper
// traverses such a column once for all its rings).
hal::LidarScan range_jittered(hal::LidarScan s, uint32_t seed) {
  Unit u(seed);
  for (auto& p : s.points) {
    const double r = std::sqrt(double(p.x) * p.x + double(p.y) * p.y + double(p.z) * p.z);
    const double f = 1.0 + u.next() * 0.03 / std::max(r, 0.1);
    p.x = static_cast<float>(p.x * f);
    p.y = static_cast<float>(p.y * f);
    p.z = static_cast<float>(p.z * f);
  }
  return s;
}

enum class Noise { Jitter, Range };

void expect_same_maps(double height, double min_z, double max_z, int stride, Noise noise = Noise::Jitter) {
  const GridMap truth = testing::house_truth();
  MapperConfig cfg;
  cfg.min_z = min_z;
  cfg.max_z = max_z;
  cfg.point_stride = stride;
  OccupancyMapper fast(truth.spec(), cfg);
  ReferenceMapper ref(truth.spec(), cfg);
  const hal::Pose poses[] = {{12.05, 8.05, height, 0.3}, {12.6, 9.3, height, 1.1},  {11.2, 4.4, height, -0.7},
                             {4.1, 4.2, height, 2.0},    {12.3, 12.6, height, 3.0}, {18.7, 11.1, height, -2.2}};
  uint32_t seed = 1;
  for (const auto& p : poses) {
    const hal::LidarScan ring = testing::ring_scan(truth, p, 16, 900, 20.0);
    const hal::LidarScan scan = noise == Noise::Jitter ? jittered(ring, seed++) : range_jittered(ring, seed++);
    fast.insert_scan(scan, p);
    ref.insert(scan, p);
    // Scanned twice from the same place: saturation and re-observation.
    fast.insert_scan(scan, p);
    ref.insert(scan, p);
  }
  const GridMap want = ref.project();
  const GridMap& got = fast.grid();
  size_t differ = 0, known = 0, occupied_want = 0, occupied_got = 0;
  for (size_t i = 0; i < want.cells().size(); ++i) {
    differ += want.cells()[i] != got.cells()[i];
    known += want.cells()[i] != Cell::Unknown;
    occupied_want += want.cells()[i] == Cell::Occupied;
    occupied_got += got.cells()[i] == Cell::Occupied;
  }
  std::printf("band [%.2f, %.2f] stride %d: %zu of %zu known cells differ, occupied %zu vs %zu\n", min_z, max_z, stride,
              differ, known, occupied_got, occupied_want);
  // Voxel by voxel: the band voxels observed, and those occupied. The two
  // traversals differ in floating point (OctoMap's 3D DDA in float points
  // with its own length cut-off, ours column by column in double), so
  // voxels a ray only grazes go either way: up to about 2.5 % inside the
  // band here. A ray cut where it leaves the band ends exactly on the face
  // of the band's bottom or top voxel, a tie either may round either way,
  // so those two levels are compared apart, with more slack. (A wrong slope
  // per ring in a column's shared traversal gives 13 % and more inside.)
  ASSERT_EQ(fast.band_levels(), ref.levels());
  const int nz = ref.levels();
  const uint64_t faces = (uint64_t{1} | uint64_t{1} << (nz - 1));
  size_t inner = 0, inner_differ = 0, face = 0, face_differ = 0;
  for (int y = 0; y < truth.height(); ++y)
    for (int x = 0; x < truth.width(); ++x) {
      const auto a = fast.band_column({x, y});
      const auto b = ref.band_column(x, y);
      const uint64_t d = (a.known ^ b.known) | ((a.occupied ^ b.occupied) & a.known & b.known);
      inner += std::popcount(b.known & ~faces);
      inner_differ += std::popcount(d & ~faces);
      face += std::popcount(b.known & faces);
      face_differ += std::popcount(d & faces);
    }
  std::printf("  voxels: %zu of %zu inside the band differ, %zu of %zu on its faces\n", inner_differ, inner, face_differ,
              face);
  EXPECT_LE(inner_differ, inner / 25) << "voxels differing: " << inner_differ << " of " << inner;
  EXPECT_LE(face_differ, face / 5) << "voxels on the band's faces differing: " << face_differ << " of " << face;
  ASSERT_GT(known, 20000u);  // a large part of the house is mapped
  ASSERT_GT(occupied_want, 500u);
  // The same voxels up to floating-point ties on voxel faces.
  EXPECT_LE(differ, known / 500) << "cells differing: " << differ << " of " << known << " known";
  EXPECT_NEAR(static_cast<double>(occupied_got), static_cast<double>(occupied_want), occupied_want * 0.01 + 1);
}

TEST(MapperReference, GroundBandEqualsPlainOctomap) { expect_same_maps(0.5, 0.1, 1.3, 2); }
TEST(MapperReference, DroneBandEqualsPlainOctomap) { expect_same_maps(1.5, 1.1, 1.8, 2); }
TEST(MapperReference, EveryPointEqualsPlainOctomap) { expect_same_maps(0.5, 0.15, 2.0, 1); }
// Organised columns: the rings of a column share one traversal.
TEST(MapperReference, ColumnsOfRingsEqualPlainOctomap) {
  expect_same_maps(0.5, 0.1, 1.3, 1, Noise::Range);
  expect_same_maps(1.5, 1.1, 1.8, 2, Noise::Range);
  expect_same_maps(0.5, 0.15, 2.0, 3, Noise::Range);
}

}  // namespace
}  // namespace dvlc::onboard
