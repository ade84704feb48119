#include "climbcover/plan/border_pass.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "climbcover/plan/planner.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// A barrel with a hatch and a wing root across the seam, as on an airliner.
GridAssets hatchAndWing() {
  GridAssets a = cylinder(80, 90, 2.0, 0.24);
  paintRect(a, 20, 20, 10, 6, label::kHatch);
  paintRect(a, 75, 50, 12, 25, label::kWing);  // rows 75..79 and 0..6
  return a;
}

// Skin distance from the robot at cell c (its radius) to cell o, around the ring.
double skinDistance(const GridAssets& a, CellIndex c, CellIndex o) {
  const GridGeometry& g = a.geometry;
  const int rows = std::min(std::abs(c.i - o.i), g.i_max - std::abs(c.i - o.i));
  const double u = a.radius[g.index(c)] * g.dtheta * rows, v = g.dz * (c.j - o.j);
  return std::sqrt(u * u + v * v);
}

}  // namespace

TEST(BorderPass, ScanTheMarginTheSweepLeaves) {
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  ASSERT_FALSE(p.borders.empty());
  const GridGeometry& g = a.geometry;
  // The sweep alone (inspection waypoints) leaves margin cells farther than
  // half the sensor from any of them; with the border passes every
  // traversable cell has a scanning waypoint within half the sensor width.
  std::size_t missed_by_sweep = 0, missed = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      if (!p.grids.traversable[g.index(i, j)]) continue;
      double sweep = 1e9, any = 1e9;
      for (const Waypoint& w : p.waypoints) {
        if (w.kind == WaypointKind::connect) continue;
        const double d = skinDistance(a, w.cell, {i, j});
        any = std::min(any, d);
        if (w.kind == WaypointKind::inspect) sweep = std::min(sweep, d);
      }
      missed_by_sweep += sweep > 0.4;
      missed += any > 0.4;
    }
  EXPECT_GT(missed_by_sweep, 20u);
  EXPECT_EQ(missed, 0u);
  // The planner's own model agrees: all of the traversable skin is scanned.
  EXPECT_EQ(p.stats.model_scanned_cells, p.stats.model_traversable_cells);
  EXPECT_GT(p.stats.model_mean_multiplicity, 1.0);
  EXPECT_LT(p.stats.model_mean_multiplicity, 1.5);
}

TEST(BorderPass, FollowTheBorderAtTheClearance) {
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  const GridGeometry& g = a.geometry;
  std::size_t traced = 0;
  for (const BorderPass& b : p.borders) {
    ASSERT_FALSE(b.cells.empty());
    for (std::size_t n = 0; n < b.cells.size(); ++n) {
      const CellIndex c = b.cells[n];
      ASSERT_TRUE(p.grids.isFree(c));
      ASSERT_EQ(p.grids.regionAt(c), p.start_region);
      if (n > 0) {
        const CellIndex u = b.cells[n - 1];
        ASSERT_TRUE(u != c && std::abs(u.i - c.i) <= 1 && std::abs(u.j - c.j) <= 1);
        ASSERT_FALSE(g.crossesSeam(u.i, c.i));
      }
    }
    if (b.cells.size() <= 2) continue;  // reach passes: two cells beside a pocket
    ++traced;
    // Every cell of a traced pass lies on the free boundary: beside a cell
    // within the clearance of an obstacle, so at most one cell farther.
    for (CellIndex c : b.cells) {
      bool beside = false;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj)
          if (g.inside(c.i + di, c.j + dj) && !p.grids.isFree(c.i + di, c.j + dj)) beside = true;
      EXPECT_TRUE(beside) << c.i << "," << c.j;
    }
  }
  EXPECT_GE(traced, 2u);  // around the hatch and along the wing root
}

TEST(BorderPass, AddLittleConnectingTravel) {
  // The passes go where they cost least: the connecting length grows by
  // less than the passes' own length would cost as separate trips.
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  // Straight-line travel between the runs' ends, with and without the passes.
  double segments_only = 0;
  CellIndex here = p.start;
  for (const RunRef& r : p.route) {
    if (r.border) continue;
    const InspectionSegment& k = p.segments[std::size_t(r.index)];
    segments_only += (a.point(here.i, here.j) - a.point(k.begin().i, k.begin().j)).norm();
    here = k.end();
  }
  double with_passes = 0;
  here = p.start;
  for (const RunRef& r : p.route) {
    const CellIndex b = r.border ? p.borders[std::size_t(r.index)].begin() : p.segments[std::size_t(r.index)].begin();
    const CellIndex e = r.border ? p.borders[std::size_t(r.index)].end() : p.segments[std::size_t(r.index)].end();
    with_passes += (a.point(here.i, here.j) - a.point(b.i, b.j)).norm();
    here = e;
  }
  EXPECT_LT(with_passes - segments_only, 0.5 * p.stats.border_length_m + 1.0);
  for (const BorderPass& b : p.borders) EXPECT_GE(b.area, 0);
}

TEST(BorderPass, PaperSpacingHasNone) {
  PlannerSettings s;
  s.spacing = PlanSpacing::paper;
  const Plan p = plan(hatchAndWing(), s);
  EXPECT_TRUE(p.borders.empty());
  for (const Waypoint& w : p.waypoints) EXPECT_NE(w.kind, WaypointKind::border);
}
