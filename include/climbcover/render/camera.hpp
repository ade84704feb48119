// The orthographic camera of the software 3D views (the paper's Figure 7).
// Orthographic rather than perspective: distances read the same everywhere
// in the picture (a scale bar holds), and the oracle is plain geometry:
//   x = cx + s (p - target) . right,   y = cy - s (p - target) . up,
//   depth = (p - target) . forward,
// with (cx, cy) = (width / 2, height / 2), s in pixels per metre, and
// right = forward x up, so a camera looking down -z with up +y has right +x.
#pragma once
#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

namespace climbcover::render {

struct Projected {
  double x = 0, y = 0;  // pixel coordinates (pixel (c, r) spans [c, c+1) x [r, r+1))
  double depth = 0;     // metres along `forward`; smaller is nearer the camera
};

class OrthoCamera {
 public:
  // `forward`: the viewing direction (camera into the scene); `up` need not
  // be orthogonal to it, only not parallel (std::invalid_argument otherwise).
  OrthoCamera(const Eigen::Vector3d& forward, const Eigen::Vector3d& up, const Eigen::Vector3d& target,
              double pixels_per_metre, cv::Size size);

  // The camera that shows all `points` inside `size` less `margin` pixels on
  // every side, centred on their projected bounding box.
  static OrthoCamera fit(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector3d& forward,
                         const Eigen::Vector3d& up, cv::Size size, int margin);

  Projected project(const Eigen::Vector3d& p) const;
  const Eigen::Vector3d& forward() const { return forward_; }
  const Eigen::Vector3d& up() const { return up_; }
  const Eigen::Vector3d& right() const { return right_; }
  double pixelsPerMetre() const { return scale_; }
  cv::Size size() const { return size_; }

 private:
  Eigen::Vector3d forward_, up_, right_, target_;
  double scale_;
  cv::Size size_;
};

}  // namespace climbcover::render
