// Inspection segments p_k (paper Definition 3.7) and their sampling
// (section 3.3). A segment is a maximal run of free cells along i (theta) in
// one column j (the paper's "row" j_k): the robot drives around the fuselage
// at constant axial position with its sensor line along the axis, covering
// delta_j columns on each side. A run is bounded by non-free cells or by the
// grid's edge rows 0 and i_max-1, so no segment crosses the theta seam.
//
// Sampling rule (full coverage). The lattice columns are j = 0, delta_j,
// 2 delta_j, ... (j0 = 0: the paper's path starts at the first cell), and
// every maximal free run in a lattice column is a segment. That alone leaves
// holes beside obstacles: call an "axial run" a maximal run of free cells
// along j within one row i. If an axial run holds a lattice column, the
// lattice segments cover all of it (its cells lie within delta_j of a lattice
// column inside the run, since lattice columns are delta_j apart and the one
// before or after the run lies outside it). If it holds none (it is shorter
// than delta_j and lies between two lattice columns, or after the last one),
// it is an orphan: taking orphans by ascending first column (then row), each
// one not yet covered gets an extra segment, the free run along i through
// its middle column. Every cell of an orphan lies within delta_j of its
// middle, and the extra segment also covers every other orphan it passes
// through. So every free cell is covered by an inspection cell in its own
// row i, within delta_j columns AND in the same axial run, i.e. by a segment
// of its own free-space region: covering never relies on a segment the robot
// cannot reach.
#pragma once
#include <cstddef>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover {

struct Traversability;

struct InspectionSegment {
  int j = 0;              // the column j_k
  int i_first = 0;        // lowest row of the run
  int i_last = 0;         // highest row of the run (inclusive)
  bool reversed = false;  // travelled from i_last down to i_first
  bool extra = false;     // added by the coverage rule, off the lattice

  int cells() const { return i_last - i_first + 1; }
  // n-th cell in travel order, n in [0, cells()).
  CellIndex at(int n) const { return {reversed ? i_last - n : i_first + n, j}; }
  CellIndex begin() const { return at(0); }         // q_b in travel order
  CellIndex end() const { return at(cells() - 1); }  // q_e in travel order
  bool contains(CellIndex c) const { return c.j == j && c.i >= i_first && c.i <= i_last; }
  bool operator==(const InspectionSegment& o) const {
    return j == o.j && i_first == o.i_first && i_last == o.i_last && reversed == o.reversed && extra == o.extra;
  }
};

// The set S in sampling order: ascending j, then ascending i_first; every
// segment in ascending i (reversed = false). grids.delta_j is the spacing.
std::vector<InspectionSegment> sampleSegments(const Traversability& grids);

// --spacing sensor (issue 13): every maximal free run along i in the given
// lattice columns, in the same order as sampleSegments. No orphan rule: the
// planner adds extra segments where its sensor model finds free cells that
// neither these nor the border passes scan (segmentThrough).
std::vector<InspectionSegment> latticeSegments(const Traversability& grids, const std::vector<int>& columns);
// The maximal free run along i through free cell c, marked extra.
InspectionSegment segmentThrough(const Traversability& grids, CellIndex c);
// Sorts into sampling order (ascending j, then i_first).
void sortSegments(std::vector<InspectionSegment>& segments);

}  // namespace climbcover
