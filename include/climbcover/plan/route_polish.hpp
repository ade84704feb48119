// Route polish (issue 14): local search over the whole travel order of runs
// once the border passes are in it.
//
// The tour (tour.hpp) orders areas, each swept whole as a boustrophedon;
// the border passes (issue 13) are then inserted one by one where each adds
// the least straight-line travel. Neither step sees the other: a pass can
// end up between two far-apart passes, and an area whose sweep would best
// be left half-way (to scan the passes beside it, then come back) cannot be.
// The polish works on the route itself, every run (inspection segment or
// border pass) a node with two ends. Moves, round after round until none
// improves:
//
// - orientation: the order fixed, every run's direction chosen by a DP over
//   two directions per run;
// - 2-opt: a stretch of the route reversed, every run in it travelled the
//   other way. Its two outer junctions are new; the inner ones are the same
//   cell pairs walked backwards (kept per junction both ways, so a
//   candidate costs O(1) from prefix sums);
// - Or-opt: a block of 1 to 3 consecutive runs moved after another run,
//   forwards or backwards.
//
// Prices: one search in all over the run ends (MultiTargetSearch::
// joinNeighbours, sparse) joins neighbouring ends by real paths, and a short
// Dijkstra on those joins gives each end its `near_ends` cheapest others by
// chains of them. New junctions are looked up there (candidates come from
// those lists, not from every pair: O(runs x near_ends) per round). Every
// price is a real path's, never below the A* cost, and a junction whose
// known path is dearer than the price a move counted on is searched by A*:
// so each move's gain holds once the planner draws the connections, and
// the route's cost only falls. The first run stays first and keeps its
// direction (it leaves from the start cell). A move may cut an area's sweep
// in two, which the issue allows where that shortens the path. Budgets
// count searches and moves, never time: the same route gives the same
// polished route.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/border_pass.hpp"
#include "climbcover/plan/connecting_segment.hpp"
#include "climbcover/plan/inspection_segment.hpp"

namespace climbcover {

struct RoutePolishSettings {
  std::size_t max_searches = 20'000;  // A* searches, over the whole polish
  std::size_t max_rounds = 64;        // scans of the route that found a move
  std::size_t max_moves_per_run = 8;  // moves, over the whole polish, per run of the route
  std::size_t near_ends = 24;         // per run end, the ends a move may join it to
};

struct RoutePolishReport {
  double cost_before = 0, cost_after = 0;  // connecting cost of the route (A* units, eq. 4)
  std::size_t orientation_moves = 0, two_opt_moves = 0, or_opt_moves = 0, searches = 0, rounds = 0;
  bool converged = true;  // false when a budget ended it
};

// Polishes `route` (from cell `start`) in place: flips InspectionSegment::reversed
// and reverses BorderPass::cells of the runs it turns round. `planned`
// receives the A* connections between consecutive runs of the result, for
// the planner to reuse. `free` as ConnectionPlanner takes it. `searched`:
// A* connections already drawn on the same grid (the optimised order's),
// taken as known instead of searched again: the same search gives the same
// path, so they change what the polish costs, not what it finds.
RoutePolishReport polishRoute(const GridGeometry& geometry, const std::vector<std::uint8_t>& free, CellIndex start,
                              std::vector<InspectionSegment>& segments, std::vector<BorderPass>& passes,
                              std::vector<RunRef>& route, std::vector<ConnectingSegment>& planned,
                              const RoutePolishSettings& settings = {},
                              const std::vector<ConnectingSegment>& searched = {});

}  // namespace climbcover
