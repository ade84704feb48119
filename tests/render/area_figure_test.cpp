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
