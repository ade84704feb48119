// The unscanned patches of a coverage result (coverage.json, what
// `climbcover coverage` writes into the plan folder, format
// "climbcover-coverage" version 1), read for export: per patch of
// "sensor_on"."patches", its area, centroid (theta, axial) and grid cell,
// so that the glTF scene and the bag can show it as a red disc of that area
// on the skin. Only the part export draws is read.
#pragma once
#include <string>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover::io {

inline constexpr const char* kCoverageJsonFile = "coverage.json";

struct UnscannedPatchMark {
  double area_m2 = 0;
  double theta = 0, axial = 0;  // the patch's centroid, the assets' frame
  CellIndex cell;               // the grid cell of the centroid
};

// Throws InputError naming `source` when the text is not JSON, not a
// coverage result, or a patch lacks its area, centroid or cell, or has a
// cell outside `geometry`.
std::vector<UnscannedPatchMark> readUnscannedPatches(const std::string& text, const std::string& source,
                                                     const GridGeometry& geometry);

}  // namespace climbcover::io
