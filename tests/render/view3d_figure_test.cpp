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

TEST(View3d, ArrowsAreDrawnAndHiddenLikeThePoints) {
  // The side view of KnownPointsLandAtTheirPixels, with an arrow along +z
  // from the first point: a black run along row 118 from x = 12 to 388.
  Scene s;
  s.points = {{0, 0, 0}, {0, 0, 10}, {0, 1, 0}};
  s.labels = {label::kHatch, label::kWing, label::kNose};
  s.spacing = 0.01;
  s.arrows = {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 10)}};
  const cv::Mat img = renderView(s, LabelTable::paper(), {"side", {1, 0, 0}, {0, 1, 0}}, {400, 200});
  for (int x = 20; x <= 380; x += 40) EXPECT_EQ(img.at<cv::Vec3b>(118, x), cv::Vec3b(0, 0, 0)) << x;
  // Seen from +x looking back (forward -x), an arrow behind a wall of points is hidden.
  Scene wall;
  for (int y = 0; y <= 40; ++y)
    for (int z = 0; z <= 100; ++z) wall.points.push_back({0, 0.05f * y, 0.1f * z});
  wall.labels.assign(wall.points.size(), label::kFuselage);
  wall.spacing = 0.1;
  wall.arrows = {{Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(1, 1, 9)}};  // in front, seen from +x
  wall.arrows.push_back({Eigen::Vector3d(-1, 1, 1), Eigen::Vector3d(-1, 1, 9)});  // behind the wall
  const cv::Mat from_plus = renderView(wall, LabelTable::paper(), {"-x", {-1, 0, 0}, {0, 1, 0}}, {400, 200});
  const cv::Mat from_minus = renderView(wall, LabelTable::paper(), {"+x", {1, 0, 0}, {0, 1, 0}}, {400, 200});
  auto black = [](const cv::Mat& m) {
    std::size_t n = 0;
    for (int y = 0; y < m.rows; ++y)
      for (int x = 0; x < m.cols; ++x) n += m.at<cv::Vec3b>(y, x) == cv::Vec3b(0, 0, 0);
    return n;
  };
  // Either side sees exactly one arrow: the one on its side of the wall.
  EXPECT_GT(black(from_plus), 200u);
  EXPECT_EQ(black(from_plus), black(from_minus));
}

TEST(View3d, NormalSceneHasOneArrowPerSampledCellAlongN) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Scene s = normalScene(a, 4, 8, 0.5);
  std::size_t expected = 0;
  for (int i = 0; i < a.geometry.i_max; i += 4)
    for (int j = 0; j < a.geometry.j_max; j += 8) expected += !std::isnan(a.radius[a.geometry.index(i, j)]);
  ASSERT_EQ(s.arrows.size(), expected);
  for (const auto& [from, to] : s.arrows) {
    EXPECT_NEAR((to - from).norm(), 0.5, 1e-9);
    // On the cylinder N is radial: the arrow points away from the axis.
    const Cylindrical c0 = a.frame.toCylindrical(from), c1 = a.frame.toCylindrical(to);
    EXPECT_NEAR(c1.rho - c0.rho, 0.5, 1e-4);
  }
}

TEST(View3d, TheTrackIsDrawnInMagenta) {
  const GridAssets a = climbcover::testing::renderAssets();
  Scene s = sceneFromGrid(a);
  // Just outside the top of the cylinder, along the axis.
  for (int j = 0; j < 60; ++j) s.track.push_back(a.frame.toCartesian(2.05, M_PI / 2, a.geometry.axial(j)));
  const cv::Mat top = renderView(s, a.labels, viewpoints(a.frame)[1], {700, 300});
  const cv::Mat side = renderView(s, a.labels, viewpoints(a.frame)[0], {700, 300});
  const auto in_top = colourCounts(top, {0, 0, top.cols, top.rows});
  const auto in_side = colourCounts(side, {0, 0, side.cols, side.rows});
  // From above: a run across most of the 700 px width; from the side: the top edge.
  EXPECT_GT(in_top.count(key(kTrackBgr)) ? in_top.at(key(kTrackBgr)) : 0u, 500u);
  EXPECT_GT(in_side.count(key(kTrackBgr)) ? in_side.at(key(kTrackBgr)) : 0u, 500u);
}
