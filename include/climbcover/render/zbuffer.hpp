// Software rasterisation for the 3D views: square point splats and thick
// lines into a colour image with a depth buffer, so that the near side of
// the fuselage hides the far side and the path disappears behind it. No
// OpenGL, no display: it runs on any headless machine, and the result
// depends only on the draw order (ties keep the first writer).
#pragma once
#include <opencv2/core.hpp>
#include <vector>

#include "climbcover/render/camera.hpp"

namespace climbcover::render {

class ZBuffer {
 public:
  ZBuffer(cv::Size size, const cv::Vec3b& background);

  // A (2 half + 1)^2 pixel square centred on p; each pixel is written when
  // p is strictly nearer than what it holds.
  void splat(const Projected& p, int half, const cv::Vec3b& colour);
  // A line from a to b, depth interpolated, `half` pixels either side; the
  // depth test uses depth - bias, so a line lying on the surface wins over
  // the surface's own splats.
  void line(const Projected& a, const Projected& b, int half, const cv::Vec3b& colour, double bias);

  const cv::Mat& image() const { return image_; }
  // Pixels written at least once (the foreground).
  std::size_t covered() const;

 private:
  void write(int x, int y, float depth, const cv::Vec3b& colour);
  cv::Mat image_;
  std::vector<float> depth_;
};

}  // namespace climbcover::render
