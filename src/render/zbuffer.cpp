#include "climbcover/render/zbuffer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace climbcover::render {

ZBuffer::ZBuffer(cv::Size size, const cv::Vec3b& background)
    : image_(size, CV_8UC3, cv::Scalar(background[0], background[1], background[2])),
      depth_(std::size_t(size.area()), std::numeric_limits<float>::infinity()) {}

void ZBuffer::write(int x, int y, float depth, const cv::Vec3b& colour) {
  if (x < 0 || y < 0 || x >= image_.cols || y >= image_.rows) return;
  float& d = depth_[std::size_t(y) * std::size_t(image_.cols) + std::size_t(x)];
  if (depth < d) {
    d = depth;
    image_.at<cv::Vec3b>(y, x) = colour;
  }
}

void ZBuffer::splat(const Projected& p, int half, const cv::Vec3b& colour) {
  if (!std::isfinite(p.x) || !std::isfinite(p.y)) return;
  const int cx = int(std::floor(p.x)), cy = int(std::floor(p.y));
  if (cx + half < 0 || cy + half < 0 || cx - half >= image_.cols || cy - half >= image_.rows) return;
  for (int y = cy - half; y <= cy + half; ++y)
    for (int x = cx - half; x <= cx + half; ++x) write(x, y, float(p.depth), colour);
}

void ZBuffer::line(const Projected& a, const Projected& b, int half, const cv::Vec3b& colour, double bias) {
  const double steps = std::ceil(std::max(std::abs(b.x - a.x), std::abs(b.y - a.y)));
  if (!std::isfinite(steps) || steps > 1e6) return;  // off any sensible picture
  // Two samples per pixel of length: with one, rounding can put consecutive
  // samples two pixels apart and leave a hole.
  const int n = std::max(1, 2 * int(steps));
  for (int k = 0; k <= n; ++k) {
    const double t = double(k) / n;
    splat({a.x + t * (b.x - a.x), a.y + t * (b.y - a.y), a.depth + t * (b.depth - a.depth) - bias}, half, colour);
  }
}

std::size_t ZBuffer::covered() const {
  return std::size_t(std::count_if(depth_.begin(), depth_.end(), [](float d) { return std::isfinite(d); }));
}

}  // namespace climbcover::render
