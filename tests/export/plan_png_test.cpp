#include "climbcover/export/plan_png.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "climbcover/export/path_ply.hpp"
#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

bool near(const cv::Vec3b& px, const Rgb& c) {
  return std::abs(int(px[2]) - c[0]) <= 2 && std::abs(int(px[1]) - c[1]) <= 2 && std::abs(int(px[0]) - c[2]) <= 2;
}

// Finds the map inside the image: the top-left pixel of cell (0, 0) is the
// first pixel of a label colour below the title. Returns the pixel of a
// cell centre from the scale the renderer uses (2000 / longest side).
cv::Point cellCentre(const cv::Mat& img, const GridGeometry& g, CellIndex c, cv::Point origin) {
  const int scale = std::min(12, std::max(1, 2000 / std::max(g.i_max, g.j_max)));
  return {origin.x + int((c.j + 0.5) * scale), origin.y + int((c.i + 0.5) * scale)};
}

}  // namespace

TEST(PlanPng, DrawsSegmentsConnectionsAndTheLabels) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const std::string png = io::planPng(a, p);
  ASSERT_GT(png.size(), 8u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  const cv::Mat img = cv::imdecode(std::vector<uchar>(png.begin(), png.end()), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  const int scale = 12;  // 2000 / 48, capped
  EXPECT_GE(img.cols, a.geometry.j_max * scale);
  EXPECT_GE(img.rows, a.geometry.i_max * scale);

  // Locate the map: the first row, scanning down column x = 12 + 1, whose
  // pixel has a label colour (fuselage blue) after the title.
  const Rgb fuselage = a.labels.find(label::kFuselage)->color;
  cv::Point origin(-1, -1);
  for (int y = 0; y < img.rows && origin.y < 0; ++y)
    if (near(img.at<cv::Vec3b>(y, 13), fuselage) || near(img.at<cv::Vec3b>(y, 13), a.labels.find(label::kWindow)->color))
      origin = {12, y};
  ASSERT_GE(origin.y, 0);

  // An inspection cell is red; between the columns of a connecting step
  // (away from the red vertical lines) the line is brown; a hatch cell far
  // from the path keeps its colour.
  const InspectionSegment& s = p.segments[std::size_t(p.sequence[std::size_t(p.sequence.size() / 2)])];
  EXPECT_TRUE(near(img.at<cv::Vec3b>(cellCentre(img, a.geometry, s.at(s.cells() / 2), origin)), io::kInspectColour));
  int brown = 0, steps = 0;
  for (const ConnectingSegment& c : p.connections) {
    std::vector<CellIndex> chain{c.from};
    chain.insert(chain.end(), c.cells.begin(), c.cells.end());
    chain.push_back(c.to);
    for (std::size_t n = 1; n < chain.size(); ++n) {
      if (chain[n].j == chain[n - 1].j) continue;
      const cv::Point u = cellCentre(img, a.geometry, chain[n - 1], origin), v = cellCentre(img, a.geometry, chain[n], origin);
      ++steps;
      brown += near(img.at<cv::Vec3b>((u + v) / 2), io::kConnectColour);
    }
  }
  EXPECT_GT(steps, 10);
  EXPECT_EQ(brown, steps);
  EXPECT_TRUE(near(img.at<cv::Vec3b>(cellCentre(img, a.geometry, {30, 22}, origin) + cv::Point(3, 3)),
                   a.labels.find(label::kHatch)->color));
}

TEST(PlanPng, IsDeterministic) {
  const GridAssets a = exportAssets();
  EXPECT_EQ(io::planPng(a, exportPlan(a)), io::planPng(a, exportPlan(a)));
}
