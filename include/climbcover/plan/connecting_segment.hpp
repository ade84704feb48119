// Connecting segments d_{k1,k2} (paper Definition 3.9) and the weighted A*
// that plans them (section 3.5, eqs. 4 to 6).
//
// Search space: the free cells, 8-connected, with no step across the theta
// seam (rows 0 and i_max-1 are not neighbours here, unlike for the
// obstacles: the robot's cable must not wind around the fuselage).
// Step cost (eq. 4 and 6): w(q_nei) * |xi_nei - xi_cur|, with
// w = 1 + |cos theta(q_nei)| (cheap on the top and bottom of the fuselage,
// where gravity loads the robot least) and the step length 1 or sqrt 2 in
// index units. Heuristic (eq. 5): the Euclidean index distance to the
// target, admissible and consistent because w >= 1. A node whose cost
// improves after it was expanded is expanded again, so the result is optimal
// even where rounding makes the heuristic inconsistent by an ulp.
// Ties in the open list go to the lower f, then the higher g (nearer the
// target), then the lower cell index, so the path does not depend on the
// heap's history.
//
// Performance: all per-cell arrays are allocated once; a search is stamped
// with a generation number, so starting one costs nothing however large the
// grid, and the heap's storage is reused across searches.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover {

struct ConnectingSegment {
  int from_segment = -1;         // k1; -1 when leaving the start cell
  int to_segment = -1;           // k2
  CellIndex from, to;            // q_e of p_k1 (or the start cell) and q_b of p_k2
  std::vector<CellIndex> cells;  // strictly between `from` and `to`, in travel order
  double cost = 0;               // eq. (4) summed from `from` to `to`
};

class ConnectionPlanner {
 public:
  // `free` is row-major over `geometry` (nonzero = the robot may go there).
  ConnectionPlanner(const GridGeometry& geometry, const std::vector<std::uint8_t>& free);

  // Optimal path from `from` to `to`: fills `between` with the cells
  // strictly between them and `cost` with its cost. Returns false (and leaves
  // both empty/0) when `to` is not reachable. Both cells must be free
  // (std::invalid_argument otherwise).
  bool connect(CellIndex from, CellIndex to, std::vector<CellIndex>& between, double& cost);

  // w(q) of eq. (6) for a free cell in row i.
  double weight(int i) const { return weight_[std::size_t(i) + 1]; }
  // Cost of one step between 8-neighbours a -> b (both free, not across the seam).
  double stepCost(CellIndex a, CellIndex b) const;
  // Nodes expanded by the last call (for benchmarks and tests).
  std::size_t expanded() const { return expanded_; }

 private:
  struct Node {
    double f, g;
    std::uint32_t idx;
  };
  GridGeometry geometry_;
  std::size_t width_ = 0;                // j_max + 2: a blocked border ring saves bounds checks
  std::vector<std::uint8_t> passable_;   // padded free mask
  std::vector<double> weight_;           // per padded row
  std::vector<double> g_;                // per padded cell, valid where stamp_ == generation_
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> parent_dir_;  // index into the 8 moves
  std::uint32_t generation_ = 0;
  std::vector<Node> heap_;
  std::vector<std::uint32_t> trace_;
  std::ptrdiff_t offset_[8];
  std::size_t expanded_ = 0;

  std::uint32_t padded(CellIndex c) const { return std::uint32_t((std::size_t(c.i) + 1) * width_ + std::size_t(c.j) + 1); }
};

}  // namespace climbcover
