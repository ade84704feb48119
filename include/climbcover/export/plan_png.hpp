// plan.png (plan output version 1): the paper's Figure 6 for a plan. The
// label image (rows theta from -180 deg at the top to +180 deg at the
// bottom, columns the axis, nose on the left), enlarged so that small grids
// stay readable (shrunk by a whole factor past 4000 cells a side), with the
// cells that are traversable but within delta_j of an obstacle paled,
// connecting segments in brown, inspection segments in red on top,
// unreachable segments in black, the start circled, the seam marked by
// dashed lines along the top and bottom edges, a title with the plan's
// figures and a legend of the colours and of the labels present.
#pragma once
#include <string>

#include "climbcover/plan/planner.hpp"

namespace climbcover::io {

// PNG bytes (8-bit BGR encoded as RGB); deterministic for a given plan.
std::string planPng(const GridAssets& assets, const Plan& plan);

}  // namespace climbcover::io
