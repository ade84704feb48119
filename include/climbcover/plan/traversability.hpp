// The planning grids derived from the label grid (paper section 3.2):
//   B, the traversability grid (eq. 3): 1 where the cell's label is traversable;
//   the free mask: B with the non-traversable cells dilated by a disk of
//     radius delta_j cells, so that the sensor footprint never overhangs an
//     obstacle;
//   O, the obstacle grid (Definition 3.6): connected components (8-connected)
//     of the dilated obstacles, ids 1..obstacles, free cells 0;
//   free-space regions: connected components (8-connected) of the free
//     cells, the space the robot can travel in one piece.
//
// Theta is periodic, and two different rules follow from it:
//   - Obstacles see across the seam. The dilation wraps (an obstacle just
//     below theta = +pi blocks the cells just above -pi, since they touch on
//     the aircraft), and two obstacle pieces that touch across the seam get
//     one id in O, because they are one obstacle on the aircraft and
//     Algorithm 1 should name it the same whichever side it is seen from.
//   - The robot does not cross the seam (the power cable must not wind
//     around the fuselage), so free-space regions are NOT joined across it:
//     they are exactly the sets the A* of section 3.5 can connect.
// The structuring element is the exact Euclidean disk {d : |d|^2 <= delta_j^2}
// (computed with an exact distance transform, linear in cells whatever
// delta_j), which is slightly rounder than OpenCV's MORPH_ELLIPSE of the same
// size. The axial ends of the grid are not obstacles: nothing lies beyond them.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover {

struct Traversability {
  GridGeometry geometry;
  int delta_j = 0;                        // dilation radius, cells (--spacing paper); nominal spacing otherwise
  double clearance_m = 0;                 // metric clearance (clearance.hpp), 0 when the margin is delta_j cells
  std::vector<std::uint8_t> traversable;  // B(i, j), 0 or 1
  std::vector<std::uint8_t> free;         // 1 where the robot's sensor centre may go
  std::vector<std::int32_t> obstacle;     // O(i, j): 0 on free cells, else 1..obstacles
  int obstacles = 0;
  std::vector<std::int32_t> region;       // 0 on non-free cells, else 1..regions
  std::vector<std::size_t> region_cells;  // cells per region; index 0 unused (0)
  int regions = 0;

  bool isFree(int i, int j) const { return free[geometry.index(i, j)] != 0; }
  bool isFree(CellIndex c) const { return isFree(c.i, c.j); }
  int obstacleAt(int i, int j) const { return obstacle[geometry.index(i, j)]; }
  int regionAt(CellIndex c) const { return region[geometry.index(c)]; }
  std::size_t freeCells() const;
  std::size_t traversableCells() const;
  // The region with the most cells (the lowest id on a tie), 0 when none.
  int largestRegion() const;
};

// B from the labels (LabelTable::traversable), then everything above.
// Throws InputError when the layers do not match the geometry or a
// traversable cell has no radius (the asset format forbids both).
Traversability computeTraversability(const GridAssets& assets, int delta_j);
// The same from a ready B (row-major, geometry.cells() entries, nonzero =
// traversable); used by tests and by callers that build B themselves.
Traversability computeTraversability(const GridGeometry& geometry, std::vector<std::uint8_t> traversable,
                                     int delta_j);
// The same with a ready free mask (the metric clearance of clearance.hpp):
// O and the regions are derived from it exactly as above.
Traversability traversabilityFromFree(const GridGeometry& geometry, std::vector<std::uint8_t> traversable,
                                      std::vector<std::uint8_t> free, int delta_j);
// B from the labels, checked as above (InputError for broken layers).
std::vector<std::uint8_t> traversabilityGrid(const GridAssets& assets);

}  // namespace climbcover
