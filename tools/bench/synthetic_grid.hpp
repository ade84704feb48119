// Synthetic grids of about ten million cells for the plan benchmarks
// (issue 6: "a synthetic grid of about 10 million cells, 1 cm on a
// wide-body"). 1759 x 5700 cells: a 2.8 m radius fuselage (17.6 m of
// circumference) and 57 m of length at 1 cm, so delta_j = 40 with the
// default 0.8 m sensor. Both are deterministic (no std:: distribution,
// whose output differs between standard libraries).
#pragma once
#include "climbcover/core/grid.hpp"

namespace climbcover::bench {

inline constexpr int kWideRows = 1759, kWideCols = 5700;
inline constexpr double kWideDz = 0.01;

// The bundled example's label grid (any resolution) resampled by nearest
// cell onto the 1 cm wide-body grid: the example's obstacles (wings, hatches,
// stabiliser, windows) at the size a real 1 cm survey would see them.
GridAssets resampleWideBody(const GridAssets& source);

// All fuselage (radius 2.8 m, radial normals) with `rectangles` hatches of
// 20..400 rows by 50..800 columns placed by a fixed linear congruential
// generator: many obstacles, hence many areas and long detours for the A*.
GridAssets randomRectangles(int rectangles = 40, unsigned seed = 1);

}  // namespace climbcover::bench
