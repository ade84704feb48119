// The oracle of the segmentation tests: how well two grids of the same
// aircraft agree on where its attached obstacles (wing, engine, stabilizer,
// winglet, appendage footprints) are.
#pragma once
#include <Eigen/Geometry>

#include "climbcover/core/grid.hpp"

namespace climbcover::test {

// Intersection over union of the cells that attached parts' footprints
// cover. The two grids may differ in frame and extent (their body points
// differ), so each cell of `a` is compared with the cell of `b` that holds
// the same place on the aircraft, and the union counts both grids' cells.
// `a_to_b` maps a's coordinates to b's (b's input moved rigidly).
double attachedIoU(const GridAssets& a, const GridAssets& b,
                   const Eigen::Isometry3d& a_to_b = Eigen::Isometry3d::Identity());

}  // namespace climbcover::test
