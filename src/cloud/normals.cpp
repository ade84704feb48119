#include "climbcover/cloud/normals.hpp"

#include <pcl/features/normal_3d_omp.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>

namespace climbcover {

void estimateNormals(LabelledCloud& cloud, const CylFrame& frame, const NormalSettings& settings) {
  auto pc = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  pc->resize(cloud.size());
  for (std::size_t k = 0; k < cloud.size(); ++k) (*pc)[k].getVector3fMap() = cloud.points[k];
  pcl::NormalEstimationOMP<pcl::PointXYZ, pcl::Normal> ne;
  ne.setInputCloud(pc);
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  if (settings.k_neighbours > 0)
    ne.setKSearch(settings.k_neighbours);
  else
    ne.setRadiusSearch(settings.radius);
  pcl::PointCloud<pcl::Normal> normals;
  ne.compute(normals);

  cloud.normals.resize(cloud.size());
  const Eigen::Vector3f ez = frame.ez().cast<float>();
  const Eigen::Vector3f o = frame.origin().cast<float>();
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    Eigen::Vector3f d = cloud.points[k] - o;
    Eigen::Vector3f radial = d - d.dot(ez) * ez;
    radial = radial.norm() > 0 ? radial.normalized() : Eigen::Vector3f::UnitX();
    Eigen::Vector3f n = normals[k].getNormalVector3fMap();
    if (!n.allFinite() || n.norm() < 0.5f) n = radial;  // too few neighbours for a plane
    n.normalize();
    // Outward: the skin's outside faces away from the axis.
    if (n.dot(radial) < 0) n = -n;
    cloud.normals[k] = n;
  }
}

}  // namespace climbcover
