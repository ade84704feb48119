#include "climbcover/render/view3d_figure.hpp"

#include <gtest/gtest.h>

#include "climbcover/render/plan_figure.hpp"
#include "render_fixture.hpp"

using namespace climbcover;
using namespace climbcover::render;
using climbcover::testing::colourCounts;
using climbcover::testing::key;

namespace {
double foreground(const cv::Mat& img) {
  std::size_t n = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) n += img.at<cv::Vec3b>(y, x) != kViewBackground;
  return double(n) / double(img.total());
}
}  // namespace

TEST(View3d, KnownPointsLandAtTheirPixels) {
  // Side view (forward +x, up +y, right +z) of three points, no normals:
  // box 10 m x 1 m in a 400 x 200 image less 12 px margins -> 37.6 px/m,
  // centred on (z, y) = (5, 0.5).
  Scene s;
  s.points = {{0, 0, 0}, {0, 0, 10}, {0, 1, 0}};
  s.labels = {label::kHatch, label::kWing, label::kNose};
  s.spacing = 0.01;  // smallest splat: 3 x 3
  const LabelTable t = LabelTable::paper();
  const Viewpoint side{"side", {1, 0, 0}, {0, 1, 0}};
  OrthoCamera cam({1, 0, 0}, {0, 1, 0}, {0, 0, 0}, 1, {1, 1});
  const cv::Mat img = renderView(s, t, side, {400, 200}, &cam);
  EXPECT_NEAR(cam.pixelsPerMetre(), 37.6, 1e-9);
  auto colour = [&](LabelId l) {
    const Rgb c = t.find(l)->color;
    return cv::Vec3b(c[2], c[1], c[0]);
  };
  EXPECT_EQ(img.at<cv::Vec3b>(118, 12), colour(label::kHatch));   // x = 200 - 37.6 * 5, y = 100 + 37.6 * 0.5
  EXPECT_EQ(img.at<cv::Vec3b>(118, 388), colour(label::kWing));   // x = 200 + 37.6 * 5
  EXPECT_EQ(img.at<cv::Vec3b>(81, 12), colour(label::kNose));     // y = 100 - 37.6 * 0.5
  EXPECT_EQ(foreground(img), 27.0 / (400 * 200));
}

TEST(View3d, EachViewpointShowsTheFuselageAndThePath) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  Scene s = sceneFromGrid(a);
  s.path = &p.waypoints;
  for (const Viewpoint& v : viewpoints(a.frame)) {
    const cv::Mat img = renderView(s, a.labels, v, {700, 300});
    const double f = foreground(img);
    EXPECT_GT(f, 0.12) << v.name;
    EXPECT_LT(f, 0.95) << v.name;
    const auto counts = colourCounts(img, {0, 0, img.cols, img.rows});
    EXPECT_GT(counts.count(key(kInspectBgr)) ? counts.at(key(kInspectBgr)) : 0u, 200u) << v.name;
  }
}

TEST(View3d, TheNearSideHidesTheFarSide) {
  // Seen from above, the top of the cylinder (theta = +90 deg) hides its
  // bottom: paint them different labels and look.
  GridAssets a = climbcover::testing::renderAssets();
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < 60; ++j)
      a.label[a.geometry.index(i, j)] = a.geometry.theta(i) > 0 ? label::kFuselage : label::kWindow;
  const Scene s = sceneFromGrid(a);
  const cv::Mat img = renderView(s, a.labels, viewpoints(a.frame)[1], {700, 300});
  std::size_t top = 0, bottom = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b c = img.at<cv::Vec3b>(y, x);
      top += c[0] > 0 && c[1] == 0 && c[2] == 0;   // shaded fuselage blue
      bottom += c[0] > 0 && c[2] > 0 && c[1] == 0; // shaded window magenta
    }
  EXPECT_GT(top, 20000u);
  EXPECT_EQ(bottom, 0u);
}

TEST(View3d, FigureStacksThreePanels) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Scene s = sceneFromGrid(a);
  const Figure f = view3dFigure(s, a.labels, a.frame, "test");
  EXPECT_EQ(f.image.cols, kViewWidth + 32);
  EXPECT_GT(f.image.rows, 3 * kViewHeight);
  EXPECT_EQ(f.map.size(), cv::Size(kViewWidth, kViewHeight));
}
