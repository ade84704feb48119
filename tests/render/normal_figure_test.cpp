#include "climbcover/render/normal_figure.hpp"

#include <gtest/gtest.h>

#include "climbcover/render/colormap.hpp"
#include "climbcover/render/grid_maps.hpp"
#include "render_fixture.hpp"

using namespace climbcover;
using namespace climbcover::render;

namespace {
// Leans every normal by `deg` from radial towards +ez.
void tilt(GridAssets& a, double deg) {
  const double r = deg * M_PI / 180;
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < a.geometry.j_max; ++j) {
      const Eigen::Vector3d n = std::cos(r) * a.frame.radial(a.geometry.theta(i)) + std::sin(r) * a.frame.ez();
      for (int c = 0; c < 3; ++c) a.normal[3 * a.geometry.index(i, j) + std::size_t(c)] = float(n[c]);
    }
}
}  // namespace

TEST(NormalFigure, TiltIsTheAngleFromRadial) {
  GridAssets a = climbcover::testing::renderAssets();
  EXPECT_NEAR(normalTiltDeg(a, 3, 5), 0, 1e-3);
  tilt(a, 30);
  EXPECT_NEAR(normalTiltDeg(a, 3, 5), 30, 1e-3);
  EXPECT_NEAR(normalTiltDeg(a, 27, 50), 30, 1e-3);
  EXPECT_TRUE(std::isnan(normalTiltDeg(a, 3, 62)));  // no surface
}

TEST(NormalFigure, ArrowsPointAlongTheAxisWhenNormalsLeanThatWay) {
  GridAssets a = climbcover::testing::renderAssets();
  tilt(a, 45);
  const Figure f = normalFigure(a);
  const int s = f.map.width / a.geometry.j_max, step = arrowStep(s);
  // Background: 45 deg on a 0..50 scale.
  const cv::Vec3b bg = colormap(45.0 / 50);
  int dark_right = 0, dark_left = 0, cells = 0;
  for (int i = step / 2; i < a.geometry.i_max; i += step)
    for (int j = step / 2; j + step < 61; j += step) {
      const int x = f.map.x + j * s + s / 2, y = f.map.y + i * s + s / 2;
      ++cells;
      // A quarter of the arrow's length to the right of its tail lies on it.
      const int dx = int(0.25 * step * s * 0.9 * std::sin(M_PI / 4));
      dark_right += f.image.at<cv::Vec3b>(y, x + dx)[1] < 100;
      dark_left += f.image.at<cv::Vec3b>(y, x - dx)[1] < 100;
      EXPECT_EQ(f.image.at<cv::Vec3b>(y + s / 2 - 1, x - dx), bg);
    }
  EXPECT_GT(cells, 10);
  EXPECT_EQ(dark_right, cells);
  EXPECT_EQ(dark_left, 0);
}
