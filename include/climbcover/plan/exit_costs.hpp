// Costs from one cell to many: the multi-target search behind the cost
// matrix of the optimised visiting order (issue 14, tour.hpp).
//
// Same search space and step cost as ConnectionPlanner (free cells,
// 8-connected, no step across the theta seam, w(q_nei) * step length, eq. 4
// and 6), so a cost it returns is exactly the cost of the connection the
// planner later draws between the same two cells. One Dijkstra per source
// settles every target it reaches, instead of one A* per pair.
//
// Truncation. The tour only ever uses the cheap edges, so a search may stop
// once `groups_wanted` target groups (an area's entry cells), not counting
// the source's own, have a target settled: it then knows the exact cost to
// every target settled so far, and for every other one that its cost is at
// least `radius` (Dijkstra settles in cost order). The caller fills the few
// unknown pairs a tour actually uses with an exact A* (optimized_order.cpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "climbcover/core/grid.hpp"

namespace climbcover::detail {
template <class Node, class Worse>
class BucketQueue;
template <class T>
class LargeArray;
}  // namespace climbcover::detail

namespace climbcover {

class MultiTargetSearch {
 public:
  // `free` is row-major over `geometry` (nonzero = the robot may go there);
  // it is read, not copied, so it must outlive the search. Nothing per cell
  // is built here: search() builds its state on first use, joinNeighbours
  // its own flood record (on 10 M cells each is a 160-240 MB first touch).
  MultiTargetSearch(const GridGeometry& geometry, const std::vector<std::uint8_t>& free);
  ~MultiTargetSearch();
  MultiTargetSearch(const MultiTargetSearch&) = delete;
  MultiTargetSearch& operator=(const MultiTargetSearch&) = delete;

  // The targets, each a free cell with a group (>= 0). Distinct cells only
  // (std::invalid_argument otherwise).
  void setTargets(const std::vector<CellIndex>& cells, const std::vector<int>& groups);

  struct Result {
    std::vector<double> cost;  // per target: exact cost, or +infinity when not settled
    double radius = 0;         // every target not settled costs at least this much
    bool complete = false;     // the search ran out of cells (nothing was cut off)
    std::size_t expanded = 0;  // cells settled
  };
  // From the free cell `source`, until every target is settled or
  // `groups_wanted` groups other than `own_group` have a settled target (0 = no limit).
  void search(CellIndex source, int own_group, std::size_t groups_wanted, Result& out);

  // Neighbouring targets joined by one search in all, however many targets
  // (after Mehlhorn's Voronoi construction): one Dijkstra from every target
  // at once labels each cell with its nearest target a, the cost from it,
  // and the cost of the same tree path walked back to a. A step x -> y with
  // x labelled a and y labelled b is then a real path a -> x -> y -> b (the
  // last part b's tree path walked backwards, which may cost a little more
  // than the best way from y to b: a step costs the weight of the cell it
  // enters). `pairs` (targets x targets, row = from) gets the cheapest such
  // path per pair of distinct targets, +infinity where no step joins them:
  // never below the exact cost; the pairs so joined connect every target of
  // a region to every other. Returns the cells settled.
  std::size_t joinNeighbours(std::vector<double>& pairs);
  // The same joins as a list, for many targets (the route polish): each
  // joined pair once, at its cheapest, sorted by (from, to).
  struct Join {
    int from = 0, to = 0;
    double cost = 0;
  };
  std::size_t joinNeighbours(std::vector<Join>& joins);

 private:
  struct Node {
    double f, g;        // f == g: the queue is shared with A*, which orders by f
    std::uint32_t idx;  // padded cell index
    std::int32_t row;   // its padded row
  };
  struct Worse {
    bool operator()(const Node& a, const Node& b) const;
  };
  using OpenList = detail::BucketQueue<Node, Worse>;
  GridGeometry geometry_;
  std::size_t width_ = 0;  // j_max + 2: a blocked border ring saves bounds checks
  std::vector<double> weight_;  // per padded row
  // Per padded cell, together so that a neighbour costs one memory access.
  struct CellState {
    double g;             // cost from the source, valid when stamp == generation_
    std::uint32_t stamp;  // generation of the search that last wrote g
    std::int32_t target;  // target index; kFree: free, no target; kBlocked: not free
  };
  static constexpr std::int32_t kFree = -1, kBlocked = -2;
  std::vector<CellState> state_;  // empty until the first search()
  const std::vector<std::uint8_t>* free_;
  std::vector<CellIndex> cells_;  // the targets
  std::vector<int> groups_;
  std::vector<std::uint32_t> group_size_;
  std::uint32_t generation_ = 0;
  std::unique_ptr<OpenList> open_;
  std::ptrdiff_t offset_[8];
  // The Dijkstra from every target at once behind joinNeighbours: per
  // padded cell, the cost from its nearest target, the cost of that tree
  // path walked back, and the target (-1: not reached).
  struct FloodCell {
    double g, back;  // g: -infinity for a blocked cell
    std::int32_t label;
  };
  std::size_t flood(detail::LargeArray<FloodCell>& cells);
  void buildState();
  std::size_t paddedCells() const { return (std::size_t(geometry_.i_max) + 2) * width_; }
  std::uint32_t padded(CellIndex c) const { return std::uint32_t((std::size_t(c.i) + 1) * width_ + std::size_t(c.j) + 1); }
};

}  // namespace climbcover
