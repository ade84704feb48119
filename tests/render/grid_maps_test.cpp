#include "climbcover/render/grid_maps.hpp"

#include <gtest/gtest.h>

#include "climbcover/render/colormap.hpp"
#include "render_fixture.hpp"

using namespace climbcover;
using namespace climbcover::render;
using climbcover::testing::colourCounts;
using climbcover::testing::key;

TEST(LabelFigure, EachLabelCoversItsShareOfTheMapExactly) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Figure f = labelFigure(a);
  const auto counts = colourCounts(f.image, f.map);
  const double per_cell = double(f.map.area()) / double(a.geometry.cells());
  std::map<LabelId, std::size_t> cells;
  for (LabelId l : a.label) ++cells[l];
  ASSERT_EQ(cells.size(), 4u);  // empty, fuselage, window, hatch
  for (const auto& [id, n] : cells) {
    const auto it = counts.find(key(a.labels.find(id)->color));
    ASSERT_NE(it, counts.end()) << a.labels.name(id);
    EXPECT_EQ(double(it->second), double(n) * per_cell) << a.labels.name(id);
  }
  EXPECT_EQ(counts.size(), cells.size());  // nothing else inside the map
}

TEST(LabelFigure, LegendShowsOnlyTheLabelsPresent) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Figure f = labelFigure(a);
  cv::Mat outside = f.image.clone();
  outside(f.map).setTo(cv::Scalar(255, 255, 255));
  const auto counts = colourCounts(outside, {0, 0, outside.cols, outside.rows});
  for (LabelId present : {label::kFuselage, label::kWindow, label::kHatch})
    EXPECT_GT(counts.count(key(a.labels.find(present)->color)), 0u) << int(present);
  for (LabelId absent : {label::kWing, label::kRearStabilizer, label::kNose})  // not grey: text edges are
    EXPECT_EQ(counts.count(key(a.labels.find(absent)->color)), 0u) << int(absent);
}

TEST(RadiusFigure, ColoursFollowTheRadiusAndNaNIsNoSurface) {
  GridAssets a = climbcover::testing::renderAssets();
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < 61; ++j) a.radius[a.geometry.index(i, j)] = float(1.5 + 0.01 * j);
  const Figure f = radiusFigure(a);
  const float lo = float(1.5), hi = float(1.5 + 0.01 * 60);  // as the layer holds them
  const int s = f.map.width / a.geometry.j_max;
  for (int j : {0, 17, 60}) {
    const cv::Vec3b got = f.image.at<cv::Vec3b>(f.map.y + 5 * s + s / 2, f.map.x + j * s + s / 2);
    EXPECT_EQ(got, colormap((float(1.5 + 0.01 * j) - lo) / (double(hi) - double(lo)))) << j;
  }
  const auto counts = colourCounts(f.image, f.map);
  EXPECT_EQ(counts.at(key(kNoSurface)), std::size_t(3 * a.geometry.i_max) * std::size_t(s * s));
  EXPECT_GE(f.image.cols, 1200);
}

TEST(RadiusFigure, AllNaNStillDraws) {
  GridAssets a = climbcover::testing::renderAssets();
  std::fill(a.radius.begin(), a.radius.end(), NAN);
  const Figure f = radiusFigure(a);
  EXPECT_EQ(colourCounts(f.image, f.map).at(key(kNoSurface)), std::size_t(f.map.area()));
}
