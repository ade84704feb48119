// orientOutward: plain Eigen, no PCL, so that `prepare` from a mesh (whose
// normals are the faces') runs it without loading the cloud plugin.
#include "climbcover/cloud/normals.hpp"

namespace climbcover {

void orientOutward(LabelledCloud& cloud, const CylFrame& frame) {
  cloud.normals.resize(cloud.size(), Eigen::Vector3f::Zero());
  const Eigen::Vector3f ez = frame.ez().cast<float>();
  const Eigen::Vector3f o = frame.origin().cast<float>();
  for (std::size_t k = 0; k < cloud.size(); ++k) {
    Eigen::Vector3f d = cloud.points[k] - o;
    Eigen::Vector3f radial = d - d.dot(ez) * ez;
    radial = radial.norm() > 0 ? radial.normalized() : Eigen::Vector3f::UnitX();
    Eigen::Vector3f n = cloud.normals[k];
    if (!n.allFinite() || n.norm() < 0.5f) n = radial;  // too few neighbours for a plane
    n.normalize();
    // Outward: the skin's outside faces away from the axis.
    if (n.dot(radial) < 0) n = -n;
    cloud.normals[k] = n;
  }
}

}  // namespace climbcover
