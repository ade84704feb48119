// Helpers for the track tests: hand-made plans on the test cylinders, so a
// test can follow an exact path without the planner choosing it.
#pragma once
#include <cmath>
#include <vector>

#include "climbcover/plan/planner.hpp"
#include "climbcover/plan/traversability.hpp"
#include "test_grids.hpp"

namespace climbcover::testing {

// A plan whose waypoints are `cells` (all `kind`, one segment), with every
// cell of the grid free, sensor width `width`.
inline Plan handPlan(const GridAssets& a, const std::vector<CellIndex>& cells, double width,
                     WaypointKind kind = WaypointKind::inspect) {
  Plan p;
  p.sensor_width = width;
  p.delta_j = 1;
  p.grids.geometry = a.geometry;
  p.grids.free.assign(a.geometry.cells(), 1);
  for (const CellIndex& c : cells) p.waypoints.push_back(makeWaypoint(a, c, kind, 0));
  p.stats.coverage.free_cells = a.geometry.cells();
  return p;
}

// Angle difference wrapped into [0, pi].
inline double angleBetween(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

}  // namespace climbcover::testing
