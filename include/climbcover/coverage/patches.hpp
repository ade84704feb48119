// The unscanned patches (issue 12): connected groups of skin samples the
// sensor never passed over, with their area, where they are, and the
// obstacle nearest to them (usually the reason they were left).
//
// Connectivity is that of the sampling strata (skin_samples.hpp): two
// strata touch when they are neighbours (8-connected) in a cell's lattice
// or across the edge of two cells, the seam included (the skin is one piece
// there; only the robot may not cross it). A stratum is unscanned when a
// sample in it is. Cells that are not skin (obstacles, no surface) separate
// patches.
#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "climbcover/coverage/skin_samples.hpp"

namespace climbcover::coverage {

struct UnscannedPatch {
  double area_m2 = 0;
  std::size_t samples = 0;
  double theta = 0, axial = 0;             // area-weighted centroid (theta by circular mean), the assets' frame
  Eigen::Vector3d position{0, 0, 0};       // area-weighted centroid in mesh coordinates (off the skin on a curve)
  CellIndex cell;                          // the grid cell of (theta, axial)
  LabelId nearest_obstacle = label::kEmpty;  // kEmpty: no obstacle on the grid
  double obstacle_distance_m = 0;          // from the patch's nearest cell to it, along the grid (cell centres)
};

// Largest first (ties: smaller theta, then axial). `assets` gives the
// obstacles (cells of a non-traversable label other than empty) and the
// radius for distances; it must be the grid `skin` was sampled on.
std::vector<UnscannedPatch> unscannedPatches(const SkinSamples& skin, const std::vector<std::uint16_t>& passes,
                                             const GridAssets& assets);

}  // namespace climbcover::coverage
