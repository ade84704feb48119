#include "climbcover/core/frame.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

namespace climbcover {

CylFrame::CylFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis, const Eigen::Vector3d& up) : o_(origin) {
  if (!(axis.norm() > 0)) throw std::invalid_argument("frame axis is zero");
  ez_ = axis.normalized();
  Eigen::Vector3d u = up - up.dot(ez_) * ez_;
  if (!(u.norm() > 1e-9 * up.norm()) || !(up.norm() > 0)) throw std::invalid_argument("frame 'up' is parallel to the axis");
  ey_ = u.normalized();
  ex_ = ey_.cross(ez_);
}

Cylindrical CylFrame::toCylindrical(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - o_;
  const double x = ex_.dot(d), y = ey_.dot(d);
  return {std::hypot(x, y), std::atan2(y, x), ez_.dot(d)};
}

Eigen::Vector3d CylFrame::radial(double theta) const { return std::cos(theta) * ex_ + std::sin(theta) * ey_; }

Eigen::Vector3d CylFrame::toCartesian(double rho, double theta, double axial) const {
  return o_ + rho * radial(theta) + axial * ez_;
}

}  // namespace climbcover
