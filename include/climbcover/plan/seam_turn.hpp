// Seam turns: the strip beside the theta seam is scanned only by the robot
// turning in place, and an order that comes back on itself leaves parts of
// it unscanned (issue 14, "coverage unchanged"; issue 13's sensor model).
//
// No leg crosses the seam (the power cable), so a run that reaches it stops
// on the cell beside it, half a cell short (0.09 m on the barrel). The skin
// from there across the seam to the cell on the other side is scanned only
// while the robot turns on that end cell with the sensor on. The line, across
// the heading, sweeps two opposite disc sectors as it turns: a quarter turn
// from along the run to +z (towards the next column up) sweeps the seam-side
// quarter disc on the -z side only, a quarter turn to -z the +z side, a half
// turn both. Between two columns that reach the seam, 0.72 m apart on the
// barrel, the strip is scanned only when the lower column's turns sweep its
// +z side and the upper one's its -z side: each reaches sqrt((w/2)^2 -
// (rho dtheta)^2) = 0.36 m along the seam, half the gap. Algorithm 1 sweeps
// an area's columns in one direction, so each column is entered from one
// side and left to the other, and its two turns sweep both sides. An order
// that comes back (the optimised tour, the polish's moves, a column split by
// an obstacle) turns some columns towards the same side twice: 0.9 m2 of the
// example's seam strip unscanned, where `areas` left 0.2 m2.
//
// addSeamTurns finds the stretches of the strip that no turn and no leg
// along a seam row sweeps, and makes a run end beside each a half turn: the
// connection leaving the run's last cell first steps back onto the run's
// cell before it, or the connection into the run's first cell arrives from
// the run's second. The robot then turns about on the end cell with the
// sensor on. Of the candidate ends beside a stretch, it takes the one that
// adds the least connecting cost (one A* search each). Every waypoint stays
// free, 8-connected and off the seam; only that one step of the connection
// is not A*'s (ConnectingSegment::seam_turn).
#pragma once
#include <cstddef>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/border_pass.hpp"
#include "climbcover/plan/connecting_segment.hpp"

namespace climbcover {

struct Traversability;
class SensorFootprint;

struct SeamTurnReport {
  std::size_t gaps = 0;   // stretches of the seam strip no turn swept, before
  std::size_t turns = 0;  // run ends made half turns
  std::size_t left = 0;   // stretches still unswept (no end beside them could turn about)
  double added_cost = 0;  // connecting cost the turns added (eq. 4)
};

// A stretch of the seam strip between two neighbouring columns that reach
// the seam, [column_low, column_high], that the turns leave unswept.
struct SeamGap {
  int column_low = 0, column_high = 0;
  double unswept_m = 0;  // its longest unswept piece along the seam
};

// The unswept stretches of the plan whose connections[n] leads into
// route[n] (Plan::route, Plan::connections) from `start`.
std::vector<SeamGap> seamGaps(const Traversability& grids, const SensorFootprint& footprint,
                              const std::vector<InspectionSegment>& segments, const std::vector<BorderPass>& passes,
                              const std::vector<RunRef>& route, const std::vector<ConnectingSegment>& connections);

// Turns run ends about where seamGaps finds stretches; rewrites those
// connections (cells and cost).
SeamTurnReport addSeamTurns(const Traversability& grids, const SensorFootprint& footprint,
                            const std::vector<InspectionSegment>& segments, const std::vector<BorderPass>& passes,
                            const std::vector<RunRef>& route, std::vector<ConnectingSegment>& connections);

}  // namespace climbcover
