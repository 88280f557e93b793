// euclidean_clusters against PCL's EuclideanClusterExtraction (the
// reference it replaces in ground_box): the same clusters, the same indices,
// in the same order, on random and LiDAR-like clouds.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "onboard/perception/euclidean_clusters.hpp"

using dvlc::hal::Point3f;
using dvlc::onboard::euclidean_clusters;
using dvlc::onboard::euclidean_clusters_pcl;

namespace {

// Blobs of points around random centres, some touching, some alone.
std::vector<Point3f> blobs(std::mt19937& rng, int n_blobs, int per_blob, double spread, double extent) {
  std::uniform_real_distribution<double> c(-extent, extent), z(0.0, 2.0);
  std::normal_distribution<double> g(0.0, spread);
  std::vector<Point3f> pts;
  for (int b = 0; b < n_blobs; ++b) {
    const double x = c(rng) + 10.0, y = c(rng) - 3.0, h = z(rng);
    for (int i = 0; i < per_blob; ++i)
      pts.push_back({static_cast<float>(x + g(rng)), static_cast<float>(y + g(rng)), static_cast<float>(h + g(rng))});
  }
  std::shuffle(pts.begin(), pts.end(), rng);
  return pts;
}

// Rings of a LiDAR sweep over a wall and a box in front of it, as the
// frustum of a grounding box sees them.
std::vector<Point3f> lidar_rows(double range, double box_range) {
  std::vector<Point3f> pts;
  for (int ring = 0; ring < 16; ++ring) {
    const double el = (-15.0 + 2.0 * ring) * M_PI / 180.0;
    for (int col = 0; col < 120; ++col) {
      const double az = (col - 60) * 0.2 * M_PI / 180.0;
      const double r = std::abs(az) < 0.05 && std::tan(el) * box_range > -0.5 ? box_range : range;
      pts.push_back({static_cast<float>(3.0 + r * std::cos(az)), static_cast<float>(1.0 + r * std::sin(az)),
                     static_cast<float>(0.5 + r * std::tan(el))});
    }
  }
  return pts;
}

void expect_same(const std::vector<Point3f>& pts, double tol, int min_size) {
  const auto want = euclidean_clusters_pcl(pts, tol, min_size);
  const auto got = euclidean_clusters(pts, tol, min_size);
  ASSERT_EQ(got.size(), want.size()) << "tolerance " << tol << " points " << pts.size();
  for (size_t k = 0; k < want.size(); ++k) EXPECT_EQ(got[k], want[k]) << "cluster " << k;
}

}  // namespace

TEST(EuclideanClusters, EmptyAndSingle) {
  EXPECT_TRUE(euclidean_clusters({}, 0.2, 1).empty());
  const auto one = euclidean_clusters({{1, 2, 3}}, 0.2, 1);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0], std::vector<int>{0});
  EXPECT_TRUE(euclidean_clusters({{1, 2, 3}}, 0.2, 2).empty());
}

TEST(EuclideanClusters, SameAsPclOnRandomBlobs) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 60; ++trial) {
    const double spread = 0.02 + 0.01 * (trial % 7);
    const auto pts = blobs(rng, 2 + trial % 9, 3 + trial % 40, spread, 0.5 + 0.1 * (trial % 10));
    for (double tol : {0.05, 0.1, 0.17, 0.3})
      for (int min_size : {1, 3})
        expect_same(pts, tol, min_size);
  }
}

TEST(EuclideanClusters, SameAsPclOnLidarRows) {
  for (double range : {2.0, 4.5, 7.7, 11.0})
    for (double tol : {0.1, 0.045 * range, 0.35}) expect_same(lidar_rows(range, range * 0.6), tol, 3);
}

TEST(EuclideanClusters, EqualSizedClustersInPclOrder) {
  // Many clusters of the same size: PCL's (unstable) sort decides their order.
  std::vector<Point3f> pts;
  for (int c = 0; c < 40; ++c)
    for (int i = 0; i < 4; ++i) pts.push_back({static_cast<float>(c * 1.0 + i * 0.05), 0.0f, static_cast<float>(c % 3)});
  std::mt19937 rng(3);
  std::shuffle(pts.begin(), pts.end(), rng);
  expect_same(pts, 0.1, 1);
}

TEST(EuclideanClusters, CoincidentPointsAsPcl) {
  std::mt19937 rng(11);
  auto pts = blobs(rng, 5, 10, 0.05, 1.0);
  pts.push_back(pts[3]);
  pts.push_back(pts[17]);
  pts.push_back({50, 50, 1});
  pts.push_back({50, 50, 1});
  expect_same(pts, 0.12, 1);
}
