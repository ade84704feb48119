// Cells that received no surface sample (issue 3, pipeline item 6).
//
// A cell without surface (radius NaN) is filled when it is bridged: along
// theta (periodic) or along the axis, the run of surface-less cells through
// it is closed on both ends by cells with a surface and is at most max_gap
// cells long (default 4: every cell of the run is within 2 cells of a
// surface cell). Its R is the linear interpolation between the two ends of
// each bridged run, the runs weighted by the inverse of their length (the
// shorter bridge is the more local one); N the same blend of the ends'
// normals, normalised. An empty cell (label 0) also takes a label: the
// majority among the run ends and its 8 neighbours that have a surface, a
// tie going to a non-traversable label (an ambiguous cell should not become
// drivable), then to the smaller id. A labelled cell without surface (skin
// enclosed by a footprint where the mesh has no skin) only gets R and N.
//
// The bridging rule, rather than "any neighbour within 2 cells", keeps a
// large missing region at its size instead of eroding its border by 2 cells.
// Fills are computed from the grid as it was before the pass and then
// applied, so a fill never feeds another one and the result is independent
// of the order of the cells.
//
// Cells not bridged stay as they are: label 0 (empty, not traversable) with
// radius NaN. Since every traversable label comes either from a sample with
// a finite radius or from a fill, no traversable cell is left without R.
#pragma once
#include <cstddef>

#include "climbcover/core/grid.hpp"

namespace climbcover {

struct HoleSettings {
  int max_gap = 4;  // longest run of surface-less cells bridged, in cells (>= 1)
};

struct HoleReport {
  std::size_t holes_filled = 0;             // empty cells given R, L and N
  std::size_t holes_left_empty = 0;         // empty cells after the pass
  std::size_t radius_filled = 0;            // labelled cells without surface given R and N
  std::size_t labelled_without_radius = 0;  // labelled cells still without R (never traversable)
};

HoleReport fillHoles(GridAssets& grid, const HoleSettings& settings = {});

}  // namespace climbcover
