// --order optimized (issue 14): the areas' visiting order, entry corners and
// directions chosen to minimise the connecting cost, instead of Algorithm 1's
// index order, lowest column first, ascending first segment.
//
// Model. Each area a_m of the start's region becomes a cluster: an ordered
// list of runs (today its inspection segments in ascending j; any pass that
// has two ends can join the list), swept as a boustrophedon. Its four
// options are the entry corner: the first or the last run, entered at its
// lower (+theta) or upper (-theta) end; the runs then alternate direction,
// so the exit corner follows from the parity of the number of runs. An
// option's internal cost is the weighted A* cost of the connections inside
// the sweep. The corners are the portals of tour.hpp. The portal x portal
// matrix comes from one Dijkstra from every corner at once
// (MultiTargetSearch::joinNeighbours, exit_costs.hpp), which joins each
// corner to its neighbours by real paths; every other pair costs, for the
// solver, the cheapest chain of joined pairs through other corners, so
// every cost is a real path's (never below the exact one). The bound matrix
// holds a lower bound per pair (the A*'s admissible row bound). The pairs
// the final tour uses are then planned exactly by A*, so its cost is that of
// the connections drawn. With --start the start cell is one more source,
// searched in full.
//
// The result is deterministic: the searches are, and the solver counts
// iterations, never time.
#pragma once
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/area.hpp"
#include "climbcover/plan/connecting_segment.hpp"
#include "climbcover/plan/inspection_segment.hpp"
#include "climbcover/plan/tour.hpp"
#include "climbcover/plan/traversability.hpp"

namespace climbcover {

struct OrderSettings {
  // Every pair by a full search per corner (the tests' oracle, small
  // grids); else one search in all and chains (docs/ordering.md).
  bool exact_matrix = false;
  std::size_t max_rounds = 16;  // solve / plan the unknown pairs it used / solve again
  TourSettings tour;
};

struct TourStatistics {
  std::size_t clusters = 0, portals = 0;
  std::size_t searches = 0;     // multi-target searches
  std::size_t expanded = 0;     // cells they settled
  std::size_t exact_pairs = 0;  // pairs planned by A* because a tour used them
  std::size_t rounds = 0, iterations = 0;
  bool converged = true;
  bool free_start = true;  // no --start: the tour chose where the path begins
  double cost = 0;         // the tour's connecting cost (A* cost units, eq. 4)
  double lower_bound = 0;  // on any tour's connecting cost, same units
};

struct OptimizedOrder {
  std::vector<int> sequence;           // segments of the region, in travel order
  std::vector<std::uint8_t> reversed;  // per segment of S
  CellIndex start;                     // the given start, or the first entry
  TourStatistics stats;
  // Connections the ordering already planned by A* between consecutive
  // segments of `sequence` (from, to, cells, cost; from_segment and
  // to_segment unset): the planner and the route polish reuse them instead
  // of searching again.
  std::vector<ConnectingSegment> connections;
};

// `segments` and `areas` as sampleSegments and decomposeAreas give them;
// only segments in region `region` are ordered.
OptimizedOrder optimizeOrder(const std::vector<InspectionSegment>& segments, const AreaDecomposition& areas,
                             const Traversability& grids, int region, const std::optional<CellIndex>& start,
                             const OrderSettings& settings = {});

// The model optimizeOrder solves, for the tests: clusters in area order,
// with `cells[p]` the cell of portal p. Internal costs by A*, the matrix as
// described above (no exact pairs filled in).
struct OrderModel {
  std::vector<std::vector<int>> runs;  // per cluster: segments in sweep order
  std::vector<CellIndex> cells;        // per portal
  std::vector<std::uint8_t> exact;     // portals x portals: 1 where cost is exact, 2 a chain, 0 a guess
  std::vector<double> bound;           // portals x portals: cost where exact, else a lower bound on it
  TourProblem problem;
  TourStatistics stats;
};
OrderModel buildOrderModel(const std::vector<InspectionSegment>& segments, const AreaDecomposition& areas,
                           const Traversability& grids, int region, const std::optional<CellIndex>& start,
                           const OrderSettings& settings = {});

}  // namespace climbcover
