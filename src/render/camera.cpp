#include "climbcover/render/camera.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <limits>
#include <stdexcept>

namespace climbcover::render {

OrthoCamera::OrthoCamera(const Eigen::Vector3d& forward, const Eigen::Vector3d& up, const Eigen::Vector3d& target,
                         double pixels_per_metre, cv::Size size)
    : target_(target), scale_(pixels_per_metre), size_(size) {
  forward_ = forward.normalized();
  up_ = up - up.dot(forward_) * forward_;
  if (!(forward.norm() > 0) || !(up_.norm() > 1e-9 * up.norm()))
    throw std::invalid_argument("OrthoCamera: up must not be parallel to forward");
  up_.normalize();
  right_ = forward_.cross(up_);
}

OrthoCamera OrthoCamera::fit(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& forward,
                             const Eigen::Vector3d& up, cv::Size size, int margin) {
  const OrthoCamera probe(forward, up, Eigen::Vector3d::Zero(), 1.0, size);
  double lo_r = std::numeric_limits<double>::infinity(), hi_r = -lo_r, lo_u = lo_r, hi_u = -lo_r;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& pf : points) {
    const Eigen::Vector3d p = pf.cast<double>();
    const double r = p.dot(probe.right_), u = p.dot(probe.up_);
    lo_r = std::min(lo_r, r), hi_r = std::max(hi_r, r), lo_u = std::min(lo_u, u), hi_u = std::max(hi_u, u);
    mean += p;
  }
  if (points.empty()) return OrthoCamera(forward, up, Eigen::Vector3d::Zero(), 1.0, size);
  mean /= double(points.size());
  const double w = std::max(1e-9, hi_r - lo_r), h = std::max(1e-9, hi_u - lo_u);
  const double s = std::min((size.width - 2.0 * margin) / w, (size.height - 2.0 * margin) / h);
  // Target: the box centre, at the points' mean depth.
  const Eigen::Vector3d target = 0.5 * (lo_r + hi_r) * probe.right_ + 0.5 * (lo_u + hi_u) * probe.up_ +
                                 mean.dot(probe.forward_) * probe.forward_;
  return OrthoCamera(forward, up, target, s, size);
}

Projected OrthoCamera::project(const Eigen::Vector3d& p) const {
  const Eigen::Vector3d d = p - target_;
  return {size_.width / 2.0 + scale_ * d.dot(right_), size_.height / 2.0 - scale_ * d.dot(up_), d.dot(forward_)};
}

}  // namespace climbcover::render
