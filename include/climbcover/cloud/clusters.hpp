// Euclidean clustering of points (PCL's EuclideanClusterExtraction): the
// cloud's counterpart of mesh connectivity, for grouping a scan's appendage
// points into pieces (issue 17). Plain data in and out, so that the segment
// stage (no PCL) can call it through the cloud plugin.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace climbcover {

struct ClusterSettings {
  double tolerance = 0.1;     // metres: points nearer than this are in one cluster
  std::size_t min_points = 1; // smaller clusters: id -1
};

// One cluster id per point, numbered by each cluster's lowest point index
// (0, 1, ...: the same input gives the same ids, whatever order PCL found
// them in); -1 for points of clusters smaller than min_points.
std::vector<std::int32_t> euclideanClusters(const std::vector<Eigen::Vector3f>& points, const ClusterSettings& settings);

}  // namespace climbcover
