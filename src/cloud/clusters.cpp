// PCL's Euclidean cluster extraction behind plain data (clusters.hpp).
#include "climbcover/cloud/clusters.hpp"

#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <limits>

namespace climbcover {

std::vector<std::int32_t> euclideanClusters(const std::vector<Eigen::Vector3f>& points, const ClusterSettings& settings) {
  std::vector<std::int32_t> id(points.size(), -1);
  if (points.empty() || !(settings.tolerance > 0)) return id;
  auto pc = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pc->resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) (*pc)[k].getVector3fMap() = points[k];
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  tree->setInputCloud(pc);
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> ec;
  ec.setClusterTolerance(settings.tolerance);
  ec.setMinClusterSize(int(std::max<std::size_t>(1, settings.min_points)));
  ec.setMaxClusterSize(std::numeric_limits<int>::max());
  ec.setSearchMethod(tree);
  ec.setInputCloud(pc);
  std::vector<pcl::PointIndices> found;
  ec.extract(found);
  // PCL orders clusters by size (ties in no promised order): renumber by
  // each cluster's lowest index.
  std::vector<std::pair<int, std::size_t>> first;
  for (std::size_t c = 0; c < found.size(); ++c)
    first.emplace_back(*std::min_element(found[c].indices.begin(), found[c].indices.end()), c);
  std::sort(first.begin(), first.end());
  for (std::size_t n = 0; n < first.size(); ++n)
    for (int k : found[first[n].second].indices) id[std::size_t(k)] = std::int32_t(n);
  return id;
}

}  // namespace climbcover
