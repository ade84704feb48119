// A diagnostic beside the oracle (footprint_iou.hpp): where two grids of one
// aircraft disagree on its attached footprints, and why, for a person to
// read (CLIMBCOVER_SEGMENT_DIFF=1 on the SegmentNamedParts tests).
#pragma once
#include "climbcover/core/cloud.hpp"
#include "climbcover/core/grid.hpp"

namespace climbcover::test {
// Prints, per label, the cells attached in both, in a only and in b only;
// the connected regions (3 cells or more) of a-only and of b-only cells
// with their theta and z ranges and what the other grid has there; and,
// with CLIMBCOVER_SEGMENT_DIFF_MAP="z0,z1", a map of that axial range.
void printAttachedDiff(const GridAssets& a, const GridAssets& b);
// Why: for a's footprint samples (attached points of `ca` within
// attach_tol of a's R) in cells that b does not see as attached, the
// label b's cloud `cb` gives the same point (densify makes the same
// points of the same triangles) and whether it lies within attach_tol of
// b's R, above or below it.
void printLostSamples(const GridAssets& a, const LabelledCloud& ca, const GridAssets& b, const LabelledCloud& cb,
                      double attach_tol);
}  // namespace climbcover::test
