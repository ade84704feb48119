#include "climbcover/render/colormap.hpp"

#include <algorithm>
#include <cmath>

namespace climbcover::render {

cv::Vec3b colormap(double t) {
  // viridis at t = 0, 1/8, ..., 1 (RGB).
  static const double kAnchors[9][3] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},  {44, 113, 142}, {33, 144, 141},
                                        {39, 173, 129}, {92, 200, 99},  {170, 220, 50}, {253, 231, 37}};
  if (!(t >= 0)) t = 0;  // also NaN
  t = std::min(t, 1.0) * 8;
  const int k = std::min(7, int(std::floor(t)));
  const double f = t - k;
  cv::Vec3b out;
  for (int c = 0; c < 3; ++c) {
    const double v = kAnchors[k][c] + f * (kAnchors[k + 1][c] - kAnchors[k][c]);
    out[2 - c] = cv::saturate_cast<uchar>(std::lround(v));  // RGB -> BGR
  }
  return out;
}

}  // namespace climbcover::render
