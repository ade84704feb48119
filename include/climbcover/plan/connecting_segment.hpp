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
// target, admissible and consistent because w >= 1. That bound ignores the
// weights, so with w up to 2 A* floods a wide ellipse around long
// connections. By default the row bound replaces it: every row between the
// cell and the target's row must be entered at least once at w(row) per
// unit of length, and every column costs at least 1 more (sqrt 2 - 1 more
// where one diagonal step enters a row and a column at once). It is
// consistent and never below the Euclidean distance, so the path is optimal
// for the same cost either way (the tests check both against Dijkstra); only
// the work differs: about 10 times fewer expansions on the paper-size grid.
// A node whose cost improves after it was expanded is expanded again, so the
// result is optimal even where rounding makes a heuristic inconsistent by an
// ulp.
// Ties in the open list go to the lower f, then the higher g (nearer the
// target), then the lower cell index, so the path does not depend on the
// heap's history.
//
// Performance: all per-cell arrays are allocated once; a search is stamped
// with a generation number, so starting one costs nothing however large the
// grid, and the open list (bucket_queue.hpp: exact order, small heaps) keeps
// its storage across searches. The per-cell
// search state (cost, stamp, parent and the free mask itself: 16 bytes, one
// cache line per 4 cells, so a neighbour costs one memory access) is written
// once per planner and then only stamped.
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover::detail {
template <class T>
class LazyZeroArray;
template <class Node, class Worse>
class BucketQueue;
}  // namespace climbcover::detail

namespace climbcover {

struct ConnectingSegment {
  int from_segment = -1;         // k1; -1 when leaving the start cell
  int to_segment = -1;           // k2
  CellIndex from, to;            // q_e of p_k1 (or the start cell) and q_b of p_k2
  std::vector<CellIndex> cells;  // strictly between `from` and `to`, in travel order
  double cost = 0;               // eq. (4) summed from `from` to `to`
  // addSeamTurns (seam_turn.hpp): the first step backs onto the run being
  // left (`back_out`), or the last arrives from the run being entered
  // (`back_in`), so the robot turns about on that run's end beside the seam.
  // The rest of the path is A*'s.
  bool back_out = false, back_in = false;
};

class ConnectionPlanner {
 public:
  enum class Heuristic : std::uint8_t {
    euclidean,  // the paper's eq. (5) as it stands
    rows,       // max(euclidean, the row bound): same paths' cost, less work
  };
  // `free` is row-major over `geometry` (nonzero = the robot may go there).
  ConnectionPlanner(const GridGeometry& geometry, const std::vector<std::uint8_t>& free,
                    Heuristic heuristic = Heuristic::rows);
  ~ConnectionPlanner();
  ConnectionPlanner(const ConnectionPlanner&) = delete;
  ConnectionPlanner& operator=(const ConnectionPlanner&) = delete;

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
    std::uint32_t idx;  // padded cell index
    std::int32_t row;   // its padded row (saves a division per expansion)
  };
  // Pop order: lower f, then higher g (nearer the target), then lower index.
  struct Worse {
    bool operator()(const Node& a, const Node& b) const;
  };
  using OpenList = detail::BucketQueue<Node, Worse>;
  GridGeometry geometry_;
  Heuristic heuristic_;
  std::size_t width_ = 0;                // j_max + 2: a blocked border ring saves bounds checks
  std::vector<double> weight_;           // per padded row
  std::vector<double> row_prefix_;       // row_prefix_[r] = sum of weight_ over padded rows < r
  struct CellState {
    double g;              // cost from the source, valid when stamp == generation_
    std::uint32_t stamp;   // generation of the search that last wrote g
    std::uint8_t parent;   // index of the move that reached the cell
    std::uint8_t passable; // the free mask (0 on the border ring), beside the state it gates
  };
  std::unique_ptr<detail::LazyZeroArray<CellState>> state_;  // per padded cell
  std::uint32_t generation_ = 0;
  std::unique_ptr<OpenList> open_;
  std::vector<std::uint32_t> trace_;
  std::ptrdiff_t offset_[8];
  std::size_t expanded_ = 0;

  std::uint32_t padded(CellIndex c) const { return std::uint32_t((std::size_t(c.i) + 1) * width_ + std::size_t(c.j) + 1); }
};

}  // namespace climbcover
