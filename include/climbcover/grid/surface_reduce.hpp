// The grid's surface R, labels G and normals N from cell-grouped samples,
// with attached parts reduced to their footprint on the skin (issue 3,
// pipeline items 4 and 5).
//
// The paper drops "Wing" points whose radius exceeds the surrounding
// fuselage's, because only the outermost point of a cell survives and a wing
// would otherwise hide the skin under it. Generalised to every attached label
// (LabelInfo::attached: wing, engine, stabilizer, winglet, rule-defined
// pylons...), in two passes:
//
//  1. Skin: each cell reduced over its skin samples only (non-attached,
//     non-empty labels, not footprint_only) with the paper's rule. This is
//     the local skin radius.
//  2. Footprints: an attached sample (footprint_only or not) is kept only when its radius is within
//     attach_tol of the local skin radius: the cell's own skin radius, or,
//     for a cell without skin, the inverse-distance-weighted mean of the
//     nearest skin cell found in each of the four grid directions within
//     skin_reach cells (theta periodic, the axis not). Kept samples are
//     where the part meets the skin: the cell takes the part's label (the
//     paper's rule among the kept samples), an obstacle over the skin, and
//     keeps the skin's R and N when it has skin, since the robot would drive
//     there. Samples farther out (a wing beyond its root, an engine hanging
//     on a pylon, a fin above a T-tail's root) are dropped; samples deeper
//     than attach_tol inside the skin (a wing box passing through the
//     fuselage) are ignored.
//
// Pass 2 reads only pass 1's skin radii, so each cell's result depends on
// nothing computed for another cell in the same pass: the output does not
// depend on the order (or the threads) in which cells are processed.
#pragma once
#include <cstddef>

#include "climbcover/core/grid.hpp"
#include "climbcover/grid/cell_reduce.hpp"
#include "climbcover/grid/samples.hpp"

namespace climbcover {

struct FootprintSettings {
  double attach_tol = 0;  // metres, > 0
  int skin_reach = 3;     // cells searched for a skin radius around a cell without skin
  ReduceRule rule;
};

struct SurfaceReport {
  std::size_t skin_cells = 0;         // cells holding at least one skin sample
  std::size_t footprint_cells = 0;    // cells labelled by an attached part's footprint
  std::size_t points_off_skin = 0;    // attached samples farther out than attach_tol: dropped
  std::size_t points_under_skin = 0;  // attached samples deeper than attach_tol inside: ignored
  std::size_t points_no_skin = 0;     // attached samples with no skin within skin_reach: dropped
  std::size_t points_unlabelled = 0;  // label 0 samples: ignored
};

// Writes label, radius and normal of every cell of `grid`, which must already
// be sized (GridAssets::resize) to the source's cell count. Cells without a
// kept sample stay label 0, radius NaN. Throws InputError on a sample label
// missing from `labels`, std::invalid_argument on bad settings or sizes.
SurfaceReport reduceSurface(const SampleSource& source, const LabelTable& labels, const FootprintSettings& settings,
                            GridAssets& grid);

// The skin radius seen from cell (i, j) by pass 2, exposed for tests: the
// cell's own value when finite, otherwise the weighted mean described above,
// NaN when no skin cell lies within reach.
float skinReference(const std::vector<float>& skin_radius, const GridGeometry& g, int i, int j, int reach);

}  // namespace climbcover
