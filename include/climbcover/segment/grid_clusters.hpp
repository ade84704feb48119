// Euclidean clustering on a uniform grid: the same partition as PCL's
// EuclideanClusterExtraction (cloud/clusters.hpp), the scan's grouping of
// appendage points into pieces (segment_cloud.hpp), at a fraction of its
// cost.
//
// Why not PCL's: its kd-tree radius searches were 2 s of the 2.6 s CPU
// that segmenting the example's 761 k points took (bench scan_segment).
// The query here has one fixed radius, the cluster tolerance, so a grid of
// cells that size answers it from the 27 cells around a point, in constant
// time per point and with no tree to build; the points are visited cell by
// cell, in memory order. The components of the graph "nearer than the
// tolerance" are found by union-find. Same graph, same components: the
// tests hold it to PCL's result point for point.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <vector>

namespace climbcover {

// One cluster id per point for the points nearer than `tolerance` metres
// chained together, numbered by each cluster's lowest point index (as
// euclideanClusters numbers them); -1 for the points of clusters of fewer
// than `min_points`. Points must be finite.
std::vector<std::int32_t> gridClusters(const std::vector<Eigen::Vector3f>& points, double tolerance,
                                       std::size_t min_points);

}  // namespace climbcover
