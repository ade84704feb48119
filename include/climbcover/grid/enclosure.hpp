// Skin enclosed by an attached part's footprint outline belongs to the part
// (issue 3, pipeline item 5).
//
// The footprint of a wing or a fin is where the part crosses the skin, a
// closed outline around its root. The skin inside (under the wing root) is
// not reachable and not worth inspecting, and leaving it traversable would
// give the planner an island it cannot reach. So, per attached label A, the
// cells not labelled A that the A cells completely enclose take label A.
//
// "Enclosed" is a connected component of the complement of A that does not
// touch the grid's first or last column (the axial ends), with theta
// periodic (row 0 and row i_max-1 are neighbours, so a root straddling the
// seam is handled). The complement is 4-connected while the outline is
// 8-connected, the pair of digital topology that makes a rasterised
// diagonal outline a closed curve: with an 8-connected complement a slanted
// edge of the outline, drawn as diagonal steps, would leak.
#pragma once
#include <cstddef>

#include "climbcover/core/grid.hpp"

namespace climbcover {

struct EnclosureReport {
  std::size_t cells_filled = 0;  // cells relabelled to the enclosing part
};

// close_cells > 0 first closes each outline morphologically (dilation, then
// erosion, by a square of 2 * close_cells + 1 cells): a scan's root outline
// has gaps where a thin trailing edge leaves the skin within the
// segmentation's tolerance, and an open outline encloses nothing. The
// cells the closing adds take the part's label too. 0 (meshes, labelled
// clouds): the outline as it is.
// Relabels in place, attached labels in increasing id order; where outlines
// nest (a fin root inside a wing root), the outer part covers the inner one.
// Radius and normal are kept: skin cells keep their radius, empty cells stay
// NaN for fillHoles to treat.
EnclosureReport fillEnclosed(GridAssets& grid, int close_cells = 0);

}  // namespace climbcover
