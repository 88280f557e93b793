#include "onboard/perception/euclidean_clusters.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>

namespace dvlc::onboard {

namespace {

// FLANN's L2_Simple over three floats, in its order of operations.
inline float squared_distance(const hal::Point3f& a, const hal::Point3f& b) {
  float result = 0.0f;
  float diff = a.x - b.x;
  result += diff * diff;
  diff = a.y - b.y;
  result += diff * diff;
  diff = a.z - b.z;
  result += diff * diff;
  return result;
}

int find_root(std::vector<int>& parent, int i) {
  while (parent[i] != i) {
    parent[i] = parent[parent[i]];
    i = parent[i];
  }
  return i;
}

// PCL's last step: clusters ordered by size, largest first (its very sort,
// so that clusters of equal size come in the same order).
void sort_by_size(std::vector<std::vector<int>>& clusters) {
  std::sort(clusters.rbegin(), clusters.rend(),
            [](const std::vector<int>& a, const std::vector<int>& b) { return a.size() < b.size(); });
}

}  // namespace

std::vector<std::vector<int>> euclidean_clusters_pcl(const std::vector<hal::Point3f>& points, double tolerance,
                                                     int min_size) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  for (const auto& p : points) cloud->push_back(pcl::PointXYZ(p.x, p.y, p.z));
  std::vector<std::vector<int>> out;
  if (cloud->empty()) return out;
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> found;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(tolerance);
  ec.setMinClusterSize(min_size);
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(tree);
  ec.setInputCloud(cloud);
  ec.extract(found);
  for (auto& c : found) out.emplace_back(c.indices.begin(), c.indices.end());
  return out;
}

std::vector<std::vector<int>> euclidean_clusters(const std::vector<hal::Point3f>& points, double tolerance,
                                                 int min_size) {
  const int n = static_cast<int>(points.size());
  std::vector<std::vector<int>> out;
  if (n == 0) return out;
  // PCL: the tolerance as a float, its square in double, then as a float.
  const float tol = static_cast<float>(tolerance);
  const float r2 = static_cast<float>(static_cast<double>(tol) * static_cast<double>(tol));
  if (!(tol > 0.0f)) return euclidean_clusters_pcl(points, tolerance, min_size);

  // Cells a little larger than the tolerance: two points closer than it lie
  // in the same or in neighbouring cells whatever the rounding.
  const double cell = static_cast<double>(tol) * 1.001 + 1e-6;
  double mx = points[0].x, my = points[0].y, mz = points[0].z;
  for (const auto& p : points) {
    mx = std::min<double>(mx, p.x);
    my = std::min<double>(my, p.y);
    mz = std::min<double>(mz, p.z);
  }
  std::vector<int64_t> cx(n), cy(n), cz(n);
  int64_t ny = 1, nz = 1;
  for (int i = 0; i < n; ++i) {
    cx[i] = static_cast<int64_t>(std::floor((points[i].x - mx) / cell));
    cy[i] = static_cast<int64_t>(std::floor((points[i].y - my) / cell));
    cz[i] = static_cast<int64_t>(std::floor((points[i].z - mz) / cell));
    ny = std::max(ny, cy[i] + 3);
    nz = std::max(nz, cz[i] + 3);
  }
  // Cell keys with a margin of one cell on each side (no negative neighbours).
  auto key = [&](int64_t x, int64_t y, int64_t z) { return ((x + 1) * ny + (y + 1)) * nz + (z + 1); };
  std::vector<std::pair<int64_t, int>> order(n);
  for (int i = 0; i < n; ++i) order[i] = {key(cx[i], cy[i], cz[i]), i};
  std::sort(order.begin(), order.end());
  std::vector<int64_t> cell_key;   // occupied cells, ascending
  std::vector<int> cell_start;     // their points: order[cell_start[c] .. cell_start[c + 1])
  for (int i = 0; i < n; ++i)
    if (i == 0 || order[i].first != order[i - 1].first) {
      cell_key.push_back(order[i].first);
      cell_start.push_back(i);
    }
  cell_start.push_back(n);

  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto unite = [&](int a, int b) {
    a = find_root(parent, a);
    b = find_root(parent, b);
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  };
  const int cells = static_cast<int>(cell_key.size());
  for (int c = 0; c < cells; ++c) {
    const int a0 = cell_start[c], a1 = cell_start[c + 1];
    const int i0 = order[a0].second;
    const int64_t x = cx[i0], y = cy[i0], z = cz[i0];
    // This cell with itself and with the 13 neighbours that sort after it.
    for (int dx = 0; dx <= 1; ++dx)
      for (int dy = dx == 0 ? 0 : -1; dy <= 1; ++dy)
        for (int dz = (dx == 0 && dy == 0) ? 0 : -1; dz <= 1; ++dz) {
          const bool same = dx == 0 && dy == 0 && dz == 0;
          int b0 = a0, b1 = a1;
          if (!same) {
            const int64_t k = key(x + dx, y + dy, z + dz);
            const auto it = std::lower_bound(cell_key.begin(), cell_key.end(), k);
            if (it == cell_key.end() || *it != k) continue;
            const auto d = static_cast<int>(it - cell_key.begin());
            b0 = cell_start[d];
            b1 = cell_start[d + 1];
          }
          for (int a = a0; a < a1; ++a) {
            const int i = order[a].second;
            for (int b = same ? a + 1 : b0; b < b1; ++b) {
              const int j = order[b].second;
              const float d2 = squared_distance(points[i], points[j]);
              if (d2 == 0.0f) return euclidean_clusters_pcl(points, tolerance, min_size);  // coincident
              if (d2 < r2) unite(i, j);
            }
          }
        }
  }
  // Components in the order of their lowest index (PCL's seeds), each
  // ascending.
  std::vector<int> component(n, -1);
  std::vector<std::vector<int>> all;
  for (int i = 0; i < n; ++i) {
    const int r = find_root(parent, i);
    if (component[r] < 0) {
      component[r] = static_cast<int>(all.size());
      all.emplace_back();
    }
    all[static_cast<size_t>(component[r])].push_back(i);
  }
  for (auto& c : all)
    if (static_cast<int>(c.size()) >= min_size) out.push_back(std::move(c));
  sort_by_size(out);
  return out;
}

}  // namespace dvlc::onboard
