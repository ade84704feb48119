// path.ply (plan output version 1): the 3D path as an ASCII PLY polyline
// that MeshLab and CloudCompare open: one vertex per waypoint in travel
// order (x y z, nx ny nz, red green blue by kind), then one edge per step
// between consecutive waypoints (vertex1 vertex2, coloured like the step:
// inspection when both ends lie in the same inspection segment). Floats with
// six decimals, so the file is deterministic.
#pragma once
#include <cstdint>
#include <string>

#include "climbcover/core/labels.hpp"
#include "climbcover/plan/planner.hpp"

namespace climbcover::io {

// The colours of the plan outputs (the paper's Figures 6 and 7): inspection
// segments red, connecting segments brown.
inline constexpr Rgb kInspectColour{220, 20, 20};
inline constexpr Rgb kConnectColour{140, 80, 30};
inline constexpr Rgb kBorderColour{90, 0, 140};  // border passes: deep violet, unlike any label

std::string pathPly(const Plan& plan);

}  // namespace climbcover::io
