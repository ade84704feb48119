#include "climbcover/cloud/normals.hpp"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

namespace climbcover {

namespace {
// PCA normals for the points `idx` (one label: one surface).
void estimateSubset(const LabelledCloud& cloud, const std::vector<std::size_t>& idx, const NormalSettings& settings,
                    std::vector<Eigen::Vector3f>& out) {
  auto pc = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pc->resize(idx.size());
  for (std::size_t k = 0; k < idx.size(); ++k) (*pc)[k].getVector3fMap() = cloud.points[idx[k]];
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(pc);
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  if (settings.k_neighbours > 0)
    ne.setKSearch(std::min<int>(settings.k_neighbours, int(idx.size())));
  else
    ne.setRadiusSearch(settings.radius);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);
  for (std::size_t k = 0; k < idx.size(); ++k) out[idx[k]] = normals[k].getNormalVector3fMap();
}
}  // namespace

void estimateNormals(LabelledCloud& cloud, const CylFrame& frame, const NormalSettings& settings) {
  // Each label is its own surface: where a wing meets the skin, neighbours
  // from the wing would tilt the skin's normals, so labels are estimated
  // apart.
  std::vector<std::vector<std::size_t>> by_label(256);
  for (std::size_t k = 0; k < cloud.size(); ++k) by_label[cloud.labels[k]].push_back(k);
  std::vector<Eigen::Vector3f> raw(cloud.size(), Eigen::Vector3f::Zero());
  for (const auto& idx : by_label)
    if (idx.size() >= 3) estimateSubset(cloud, idx, settings, raw);

  cloud.normals = std::move(raw);
  orientOutward(cloud, frame);
}

}  // namespace climbcover
