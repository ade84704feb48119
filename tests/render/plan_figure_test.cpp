#include "climbcover/render/plan_figure.hpp"

#include <gtest/gtest.h>

#include "render_fixture.hpp"

using namespace climbcover;
using namespace climbcover::render;
using climbcover::testing::colourCounts;
using climbcover::testing::key;

namespace {
cv::Vec3b vec(const cv::Scalar& s) { return {uchar(s[0]), uchar(s[1]), uchar(s[2])}; }

cv::Point centreOf(const Figure& f, const GridGeometry& g, CellIndex c) {
  const int s = f.map.width / g.j_max;
  return {f.map.x + c.j * s + s / 2, f.map.y + c.i * s + s / 2};
}
}  // namespace

TEST(PlanFigure, DrawsInspectionAndConnectingSegmentsAndTheStart) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  const Figure f = planFigure(a, p, "plan");
  const cv::Vec3b red = vec(kInspectBgr);
  // The middle cell of every segment travelled is red (drawn last but the marks).
  const cv::Point end = centreOf(f, a.geometry, p.waypoints.back().cell), start = centreOf(f, a.geometry, p.start);
  for (int k : p.sequence) {
    const InspectionSegment& s = p.segments[std::size_t(k)];
    const cv::Point c = centreOf(f, a.geometry, s.at(s.cells() / 2));
    if (cv::norm(c - end) < 40 || cv::norm(c - start) < 40) continue;
    EXPECT_EQ(f.image.at<cv::Vec3b>(c), red) << k;
  }
  const auto counts = colourCounts(f.image, f.map);
  EXPECT_GT(counts.count(key(kConnectBgr)) ? counts.at(key(kConnectBgr)) : 0u, 100u);
  const cv::Vec3b green = vec(kStartBgr);
  EXPECT_EQ(f.image.at<cv::Vec3b>(start), green);
}

TEST(PlanFigure, TheBaselineLooksDifferent) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Figure areas = planFigure(a, climbcover::testing::renderPlan(a), "plan");
  const Figure none = planFigure(a, climbcover::testing::renderPlan(a, PlanOrder::none), "plan");
  ASSERT_EQ(areas.image.size(), none.image.size());
  EXPECT_GT(cv::norm(areas.image(areas.map), none.image(none.map), cv::NORM_L1), 0);
}

TEST(TrackFigure, DrawsTheTrackWhereItsSamplesAre) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  const GridGeometry& g = a.geometry;
  Track t;
  for (int n = 0; n <= 100; ++n) {  // a straight run along the axis at row 20
    TrackSample s;
    s.time_s = 0.1 * n;
    s.theta = g.theta(20) + 0.2 * g.dtheta;
    s.axial = g.axial(2) + n * 0.12;
    t.samples.push_back(s);
  }
  const Figure f = trackFigure(a, p, t);
  const cv::Vec3b magenta = vec(kTrackBgr);
  const int s = f.map.width / g.j_max;
  for (int n = 1; n < 100; n += 7) {
    const double x = f.map.x + (t.samples[n].axial - g.z_min) / g.dz * s;
    const double y = f.map.y + (t.samples[n].theta - g.theta_min) / g.dtheta * s;
    EXPECT_EQ(f.image.at<cv::Vec3b>(int(std::lround(y)), int(std::lround(x))), magenta) << n;
  }
}

TEST(TrackFigure, ASeamCrossingIsNotDrawnAcrossTheMap) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  const GridGeometry& g = a.geometry;
  Track t;
  for (int n = 0; n < 20; ++n) {  // creeping across theta = +-pi at a fixed axial position
    TrackSample s;
    s.time_s = n;
    s.theta = M_PI - 0.1 + 0.01 * n;
    s.axial = g.axial(30);
    t.samples.push_back(s);
  }
  const Figure f = trackFigure(a, p, t);
  const cv::Rect middle(f.map.x, f.map.y + f.map.height / 4, f.map.width, f.map.height / 2);
  EXPECT_EQ(colourCounts(f.image, middle).count(key(kTrackBgr)), 0u);
  EXPECT_GT(colourCounts(f.image, f.map).count(key(kTrackBgr)), 0u);  // both ends are drawn
}
