// The visiting order as a generalised travelling-salesman problem (issue 14).
//
// A cluster is a run of work the robot does in one go (an area's sweep, or
// half of one where the sweep is split); it can be done in one of four
// options, each with an entry cell, an exit cell and an internal cost (the
// connections inside the run). Entry and exit cells are "portals": a
// portal x portal matrix holds the connection cost from an exit to an entry.
// The tour is an open path: from a fixed start cell (start_cost per portal)
// or from anywhere (no start_cost: the path begins at the first entry), every
// cluster once, ending wherever the last one ends.
//
// Solver (solveTour). Constructions: the given seed order (Algorithm 1's, so
// the result is never worse than it in this model) and nearest-neighbour
// tours from several first clusters; each is improved by local search until
// no move improves: the options of a fixed order are chosen optimally by a
// dynamic programme over the 4 options (the direction flips), then 2-opt
// (reverse a stretch of the order, each of its clusters run backwards) and
// Or-opt (move a stretch of 1 to 3 clusters elsewhere, forwards or
// backwards; a single cluster with each of its options). Then an iterated
// local search: `kicks` double-bridge perturbations of the best tour, each
// improved again and kept when cheaper. Every candidate move counts one iteration against
// max_iterations, never wall time, so the same problem gives the same tour.
//
// exactTour is the Held-Karp dynamic programme over subsets x cluster x
// option: the oracle of the tests, for up to ~12 clusters.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace climbcover {

struct TourOption {
  int entry = 0, exit = 0;  // portals
  double internal = 0;      // cost of the connections inside the cluster
};

struct TourProblem {
  std::size_t portals = 0;
  std::vector<std::array<TourOption, 4>> clusters;
  std::vector<double> cost;        // portals x portals, row = exit, column = entry
  std::vector<double> start_cost;  // per portal; empty: free start
  double edge(int exit, int entry) const { return cost[std::size_t(exit) * portals + std::size_t(entry)]; }
  double startEdge(int entry) const { return start_cost.empty() ? 0.0 : start_cost[std::size_t(entry)]; }
  // The option that runs option `o` of cluster c backwards, when it has one
  // (entry and exit swapped), else -1.
  int reversedOption(std::size_t c, int o) const;
};

struct Tour {
  std::vector<int> order;   // clusters in visiting order
  std::vector<int> option;  // per position in `order`
  double cost = 0;          // start edge + internal costs + edges between clusters
};

struct TourSettings {
  std::size_t max_iterations = 100'000;  // candidate moves, over all restarts and kicks
  std::size_t restarts = 2;                // nearest-neighbour constructions besides the seed
  std::size_t kicks = 50;                  // double-bridge perturbations of the best tour
};

struct TourReport {
  std::size_t iterations = 0;  // candidate moves evaluated
  bool converged = true;       // false when max_iterations cut the search short
};

double tourCost(const TourProblem& p, const Tour& t);
// `seed`: an order of all clusters (may be empty).
Tour solveTour(const TourProblem& p, const std::vector<int>& seed, const TourSettings& settings,
               TourReport* report = nullptr);
// A lower bound on any tour's cost: the larger of (a) every cluster but the
// first entered from some exit (or the start) and every cluster but the
// last left to some entry, at the cheapest such edge plus its cheapest
// internal cost, and (b) the assignment relaxation, each cluster with
// exactly one successor and one predecessor (docs/ordering.md).
double tourLowerBound(const TourProblem& p);
Tour exactTour(const TourProblem& p);

}  // namespace climbcover
