#include "climbcover/render/area_figure.hpp"

#include <gtest/gtest.h>

#include <set>

#include "render_fixture.hpp"

using namespace climbcover;
using namespace climbcover::render;
using climbcover::testing::colourCounts;
using climbcover::testing::key;

TEST(AreaFigure, AreaColoursAreDistinctAndNeverGrey) {
  std::set<std::uint32_t> seen;
  for (std::size_t m = 0; m < 4096; ++m) {
    const cv::Vec3b c = areaColour(m);
    EXPECT_TRUE(seen.insert(key(c)).second) << m;
    const int spread = std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]});
    EXPECT_GT(spread, 60) << m;
  }
}

TEST(AreaFigure, EveryFreeCellIsSweptByASegmentOfItsArea) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  const std::vector<int> area = areaOfCells(p);
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const int m = area[g.index(i, j)];
      if (!p.grids.isFree(i, j)) {
        EXPECT_EQ(m, -1);
        continue;
      }
      ASSERT_GE(m, 0) << i << "," << j;
      bool found = false;
      for (int k : p.areas.areas[std::size_t(m)].segments) {
        const InspectionSegment& s = p.segments[std::size_t(k)];
        found |= i >= s.i_first && i <= s.i_last && std::abs(s.j - j) <= p.delta_j;
      }
      EXPECT_TRUE(found) << i << "," << j;
    }
}

TEST(AreaFigure, ShowsOneColourPerAreaAndObstaclesInGrey) {
  const GridAssets a = climbcover::testing::renderAssets();
  const Plan p = climbcover::testing::renderPlan(a);
  ASSERT_GE(p.areas.areas.size(), 4u);
  const Figure f = areaFigure(a, p);
  const auto counts = colourCounts(f.image, f.map);
  std::size_t shown = 0;
  for (std::size_t m = 0; m < p.areas.areas.size(); ++m) shown += counts.count(key(areaColour(m)));
  EXPECT_EQ(shown, p.areas.areas.size());
  for (std::size_t m = p.areas.areas.size(); m < p.areas.areas.size() + 50; ++m)
    EXPECT_EQ(counts.count(key(areaColour(m))), 0u) << m;
  // Obstacles (not traversable) in dark grey: their share of the map, less
  // what the area labels cover.
  std::size_t obstacle_cells = 0;
  for (std::uint8_t t : p.grids.traversable) obstacle_cells += !t;
  const double per_cell = double(f.map.area()) / double(a.geometry.cells());
  const double grey = double(counts.at(key(kObstacleGrey)));
  EXPECT_LE(grey, obstacle_cells * per_cell + 100);  // a few anti-aliased text pixels land on the grey
  EXPECT_GE(grey, 0.9 * obstacle_cells * per_cell);
  EXPECT_GT(counts.at(key(kMarginGrey)), 0u);
}

TEST(AreaFigure, AreaLabelsSitOnTheirOwnAreasAndNoneCoversAnother) {
  // A skin crowded with small hatches, so that many small areas lie side by
  // side and labels at their centres would cover each other.
  GridAssets a = climbcover::testing::cylinder(40, 64, 2.0, 0.25);
  for (int i = 2; i < 38; i += 9)
    for (int j = 3; j < 60; j += 7) climbcover::testing::paintRect(a, i, j, 3, 2, label::kHatch);
  const Plan p = climbcover::testing::renderPlan(a);
  ASSERT_GE(p.areas.areas.size(), 20u);
  const std::vector<int> area = areaOfCells(p);
  const MapFigure fig(a.geometry, {"t"}, {});
  const std::vector<AreaLabel> labels = areaLabels(p, area, fig, 0.33);
  ASSERT_EQ(labels.size(), p.areas.areas.size());
  const GridGeometry& g = a.geometry;
  std::size_t moved = 0, shortened = 0;
  for (std::size_t x = 0; x < labels.size(); ++x) {
    const AreaLabel& l = labels[x];
    SCOPED_TRACE(l.text);
    EXPECT_TRUE(l.place.clear);
    EXPECT_EQ(l.place.box & fig.mapRect(), l.place.box);
    const cv::Rect& b = l.place.box;
    for (std::size_t y = x + 1; y < labels.size(); ++y)
      EXPECT_FALSE(overlaps(cv::Rect(b.x - 3, b.y - 3, b.width + 6, b.height + 6), labels[y].place.box)) << labels[y].text;
    // The box's centre, or the anchor of its leader line, is the centre of
    // one of its area's cells.
    const cv::Point c = l.place.leader ? l.place.anchor
                                       : cv::Point(l.place.box.x + l.place.box.width / 2, l.place.box.y + l.place.box.height / 2);
    bool on_area = false;
    double si = 0, sj = 0, n = 0, best = 1e300;
    for (int i = 0; i < g.i_max; ++i)
      for (int j = 0; j < g.j_max; ++j) {
        if (area[g.index(i, j)] != int(l.area)) continue;
        const cv::Point2d q = fig.pixel(i + 0.5, j + 0.5);
        on_area |= cv::Point(int(std::lround(q.x)), int(std::lround(q.y))) == c;
        si += i + 0.5, sj += j + 0.5, n += 1;
      }
    EXPECT_TRUE(on_area);
    // Count the labels that had to leave the cell nearest their centre.
    const cv::Point2d centre = fig.pixel(si / n, sj / n);
    for (int i = 0; i < g.i_max; ++i)
      for (int j = 0; j < g.j_max; ++j)
        if (area[g.index(i, j)] == int(l.area)) {
          const cv::Point2d q = fig.pixel(i + 0.5, j + 0.5);
          best = std::min(best, std::hypot(q.x - centre.x, q.y - centre.y));
        }
    moved += l.place.leader || std::hypot(c.x - centre.x, c.y - centre.y) > best + 1.5;
    shortened += l.text.find('(') == std::string::npos;
    EXPECT_EQ(l.text.rfind(std::to_string(l.area), 0), 0u);
  }
  // The layout was put to work: some labels did not get their first place.
  EXPECT_GT(moved + shortened, 0u);
}
