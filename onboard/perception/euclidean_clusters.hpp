#pragma once
// Euclidean clusters of a small point cloud (a box's LiDAR frustum), the
// same as pcl::EuclideanClusterExtraction with a sorted pcl::search::KdTree
// finds them, without building a k-d tree: points are hashed into cells of
// the tolerance's size and neighbours are tested in float as FLANN's L2
// does (squared distance below the squared tolerance), so the components,
// the indices in each (ascending) and the order of the clusters (PCL's
// sort by size, largest first) are PCL's. Clouds with two coincident points
// (where PCL's search skips a neighbour rather than the query point) are
// handed to PCL itself.
#include <vector>

#include "hal/types.hpp"

namespace dvlc::onboard {

// Clusters of at least `min_size` points, as index lists into `points`.
std::vector<std::vector<int>> euclidean_clusters(const std::vector<hal::Point3f>& points, double tolerance,
                                                 int min_size);

// PCL's own extraction, the reference (tests; coincident points).
std::vector<std::vector<int>> euclidean_clusters_pcl(const std::vector<hal::Point3f>& points, double tolerance,
                                                     int min_size);

}  // namespace dvlc::onboard
