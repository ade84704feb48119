// The oracle of the segmentation tests: how well two grids of the same
// aircraft agree on where its attached obstacles (wing, engine, stabilizer,
// winglet, appendage footprints) are.
#pragma once
#include <Eigen/Geometry>

#include "climbcover/core/cloud.hpp"
#include "climbcover/core/grid.hpp"
#include "climbcover/grid/unfold.hpp"

namespace climbcover::test {

// Intersection over union of the cells that attached parts' footprints
// cover. The two grids may differ in frame and extent (their body points
// differ), so each cell of `a` is compared with the cell of `b` that holds
// the same place on the aircraft, and the union counts both grids' cells.
// `a_to_b` maps a's coordinates to b's (b's input moved rigidly).
double attachedIoU(const GridAssets& a, const GridAssets& b,
                   const Eigen::Isometry3d& a_to_b = Eigen::Isometry3d::Identity());

// What a scan of the outside can see of `grid`'s attached parts: the grid
// unfolded again from `cloud` (the dense cloud it was unfolded from, same
// frame and settings) without the attached-part points that lie deeper
// than `hidden` metres under the skin R of their cell (a wing running on
// under a belly fairing). The footprints then are where the parts meet the
// visible skin. The grid's geometry is kept (its axial range is fixed).
GridAssets visibleFootprints(const GridAssets& grid, const LabelledCloud& cloud, UnfoldSettings settings,
                             double hidden);

}  // namespace climbcover::test
