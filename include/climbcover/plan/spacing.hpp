// Spacing of the inspection segments (issue 13).
//
// --spacing paper: the paper's lattice, columns delta_j = floor(l_sensor /
// (2 dz)) apart from j = 0: half the sensor's width, so most of the skin is
// scanned three times with the paper's 0.8 m sensor on 0.24 m columns.
//
// --spacing sensor (the default): neighbouring segments are spaced so that
// their sensor footprints meet with `overlap` metres to spare, measured on
// the skin: the distance along the surface between two lattice columns,
// sum over the columns between them of the meridian step
// sqrt(dz^2 + (rho(j+1) - rho(j))^2), taken at the row where it is largest,
// stays within l_sensor - overlap. Where the skin is inclined to the axis
// (nose, tail cone, fairings) the axial spacing shrinks accordingly. The
// first column lies within (l_sensor - overlap) / 2 - dz / 2 of the grid's
// first column's centre on the skin (the cell's own half-width is skin too),
// and so does the last from the last column.
#pragma once
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover {

struct Lattice {
  std::vector<int> columns;   // ascending
  // Per grid column j: the lattice column before the first lattice column
  // >= j, i.e. the column a segment in j follows in Algorithm 1 (j - delta_j
  // for the paper's lattice); a very negative number when there is none.
  std::vector<int> previous;
};

// j = 0, delta_j, 2 delta_j, ... (the paper's).
Lattice paperLattice(const GridGeometry& geometry, int delta_j);

// The skin-following lattice above, `pitch_m` = l_sensor - overlap; the
// steps are measured over the traversable cells (B, nonzero) with a radius.
Lattice sensorLattice(const GridAssets& assets, const std::vector<std::uint8_t>& traversable, double pitch_m);

}  // namespace climbcover
