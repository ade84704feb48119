#include "climbcover/render/map_figure.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "render_fixture.hpp"

using namespace climbcover;
using namespace climbcover::render;

TEST(MapFigure, CellsMapToWholePixelBlocks) {
  const GridGeometry g = GridGeometry::ring(40, 64, 0.25);
  MapFigure fig(g, {"title"}, {});
  // min(1400 / 64, 800 / 40) = 20 pixels per cell.
  EXPECT_EQ(fig.scale(), 20);
  EXPECT_EQ(fig.mapRect().size(), cv::Size(64 * 20, 40 * 20));
  const cv::Rect m = fig.mapRect();
  EXPECT_EQ(fig.centre({0, 0}), cv::Point(m.x + 10, m.y + 10));
  EXPECT_EQ(fig.centre({39, 63}), cv::Point(m.x + 63 * 20 + 10, m.y + 39 * 20 + 10));
  // (theta, axial) of a cell centre lands on the cell's centre, whatever turn.
  for (CellIndex c : {CellIndex{0, 0}, CellIndex{17, 33}, CellIndex{39, 63}})
    for (int turn : {-1, 0, 2}) {
      const cv::Point2d p = fig.pixelOf(g.theta(c.i) + turn * 2 * M_PI, g.axial(c.j));
      EXPECT_NEAR(p.x, m.x + (c.j + 0.5) * 20, 1e-6);
      EXPECT_NEAR(p.y, m.y + (c.i + 0.5) * 20, 1e-6);
    }
  const Figure f = fig.finish();
  EXPECT_GE(f.image.cols, 1200);
  EXPECT_TRUE((cv::Rect(0, 0, f.image.cols, f.image.rows) & f.map) == f.map);
}

TEST(MapFigure, PaintCellsFillsEachBlockWithItsCell) {
  const GridGeometry g = GridGeometry::ring(12, 30, 0.5);
  MapFigure fig(g, {"t"}, {});
  cv::Mat cells(g.i_max, g.j_max, CV_8UC3);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) cells.at<cv::Vec3b>(i, j) = cv::Vec3b(uchar(i * 20), uchar(j * 8), 7);
  fig.paintCells(cells);
  const Figure f = fig.finish();
  const int s = int(fig.scale());
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j)
      for (cv::Point d : {cv::Point(0, 0), cv::Point(s - 1, s - 1)})
        ASSERT_EQ(f.image.at<cv::Vec3b>(f.map.y + i * s + d.y, f.map.x + j * s + d.x), cells.at<cv::Vec3b>(i, j));
}

TEST(MapFigure, LargeGridsShrinkToFit) {
  const GridGeometry g = GridGeometry::ring(2000, 6000, 0.01);
  MapFigure fig(g, {"t"}, {});
  EXPECT_LT(fig.scale(), 1);
  EXPECT_LE(fig.mapRect().width, 1400);
  EXPECT_LE(fig.mapRect().height, 800);
}

TEST(MapFigure, LegendRowsAddHeight) {
  const GridGeometry g = GridGeometry::ring(40, 64, 0.25);
  std::vector<LegendEntry> many(30, LegendEntry{cv::Scalar(0, 0, 255), "an entry with a fairly long text"});
  const Figure few = MapFigure(g, {"t"}, {many[0]}).finish();
  const Figure lots = MapFigure(g, {"t"}, many).finish();
  EXPECT_GT(lots.image.rows, few.image.rows);
  EXPECT_EQ(lots.map, few.map);
}

TEST(MapFigure, NiceSteps) {
  EXPECT_DOUBLE_EQ(niceStep(58, 10), 10);  // 5.8 -> 10
  EXPECT_DOUBLE_EQ(niceStep(40, 10), 5);
  EXPECT_DOUBLE_EQ(niceStep(1, 5), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(0.09, 9), 0.01);
}
