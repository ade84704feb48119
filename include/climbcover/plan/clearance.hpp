// Metric clearance (issue 13): the robot's centre stays more than
// `clearance` metres from every non-traversable cell, measured on the skin.
//
// The paper dilates B by a disk of delta_j cells (traversability.hpp), a
// circle in cells. Cells are rho dtheta by dz, 0.18 m by 0.24 m on a barrel
// and a few centimetres by 0.24 m near a nose, so that disk is an ellipse on
// the aircraft whose size follows the grid, not the robot. Here the distance
// from a candidate cell c to an obstacle cell o is
//     d(c, o) = sqrt((rho(c) * dtheta * |i_c - i_o|_theta)^2 + (dz * (j_c - j_o))^2)
// with |.|_theta the row distance around the ring (obstacles are seen across
// the seam, as for the paper's dilation) and rho(c) the radius under the
// robot: a true circle of radius `clearance` on the skin around the robot,
// at every radius. c is free when it is traversable and d(c, o) > clearance
// for every non-traversable o.
//
// Exact and linear in cells: per column, the row distance to the nearest
// obstacle cell (two periodic sweeps); then a cell looks at the columns
// within floor(clearance / dz) of its own, where only that nearest obstacle
// of each column can decide (d grows with the row distance).
#pragma once
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover {

// The free mask (1 = the robot's centre may go there) for B = `traversable`
// (row-major, nonzero = traversable) and `radius` (per cell, metres; only
// read on traversable cells, which must have a finite one). Throws
// InputError naming --clearance when it is negative or not finite.
std::vector<std::uint8_t> clearanceFree(const GridGeometry& geometry, const std::vector<std::uint8_t>& traversable,
                                        const std::vector<float>& radius, double clearance);

}  // namespace climbcover
