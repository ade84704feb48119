// Grids and plans for the render tests, built in memory (no files): an
// ideal cylinder with hatches, a window band and a cell without surface.
#pragma once
#include <map>
#include <opencv2/core.hpp>

#include "climbcover/plan/planner.hpp"
#include "climbcover/render/map_figure.hpp"
#include "test_grids.hpp"

namespace climbcover::testing {

inline GridAssets renderAssets() {
  GridAssets a = cylinder(40, 64, 2.0, 0.25);
  a.frame = CylFrame({1, 2, -3}, {0, 0, 1}, {0, 1, 0});
  paintRect(a, 8, 20, 8, 6, label::kHatch);
  paintRect(a, 24, 40, 6, 8, label::kHatch);
  paintRect(a, 30, 4, 2, 50, label::kWindow);
  // No surface in the last columns (behind the tail cone).
  for (int i = 0; i < 40; ++i)
    for (int j = 61; j < 64; ++j) {
      a.label[a.geometry.index(i, j)] = label::kEmpty;
      a.radius[a.geometry.index(i, j)] = NAN;
    }
  return a;
}

inline Plan renderPlan(const GridAssets& a, PlanOrder order = PlanOrder::areas) {
  PlannerSettings s;
  s.delta_j = 2;
  s.order = order;
  return plan(a, s);
}

// Pixels of each BGR colour inside `r`.
inline std::map<std::uint32_t, std::size_t> colourCounts(const cv::Mat& img, const cv::Rect& r) {
  std::map<std::uint32_t, std::size_t> out;
  for (int y = r.y; y < r.y + r.height; ++y)
    for (int x = r.x; x < r.x + r.width; ++x) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      ++out[std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16];
    }
  return out;
}
inline std::uint32_t key(const cv::Vec3b& c) { return std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16; }
inline std::uint32_t key(const cv::Scalar& c) { return key(cv::Vec3b(uchar(c[0]), uchar(c[1]), uchar(c[2]))); }
inline std::uint32_t key(const Rgb& c) { return key(cv::Vec3b(c[2], c[1], c[0])); }

}  // namespace climbcover::testing
