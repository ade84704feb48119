#include "climbcover/plan/optimized_order.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>

#include "climbcover/plan/connecting_segment.hpp"
#include "climbcover/plan/exit_costs.hpp"

namespace climbcover {
namespace {

// Option o = 2 * end + side: end 0 enters at the first run, 1 at the last;
// side 0 enters a run at its lower end (i_first, travelling +theta), 1 at
// its upper end.
int optionEnd(int o) { return o / 2; }
int optionSide(int o) { return o % 2; }

CellIndex corner(const InspectionSegment& s, int side) { return {side == 0 ? s.i_first : s.i_last, s.j}; }

// The runs of cluster `runs` in option o's order, with whether each is
// travelled reversed (from i_last down).
void sweep(const std::vector<int>& runs, int o, std::vector<int>& order, std::vector<std::uint8_t>& reversed) {
  order = runs;
  if (optionEnd(o) == 1) std::reverse(order.begin(), order.end());
  reversed.resize(order.size());
  for (std::size_t t = 0; t < order.size(); ++t) reversed[t] = std::uint8_t((optionSide(o) ^ int(t & 1)) != 0);
}

CellIndex beginOf(const InspectionSegment& s, bool rev) { return rev ? CellIndex{s.i_last, s.j} : CellIndex{s.i_first, s.j}; }
CellIndex endOf(const InspectionSegment& s, bool rev) { return rev ? CellIndex{s.i_first, s.j} : CellIndex{s.i_last, s.j}; }

constexpr double kGuess = 4.0;  // times the bound, for a pair no path joined (none does in one region)


constexpr double kNoEdge = std::numeric_limits<double>::infinity();

// All-pairs shortest chains in place over an n x n matrix (kNoEdge: no edge).
// Row k is copied out so that the compiler knows the rows do not alias and
// vectorises the inner loop (a third of the time on 116 portals); a == k
// changes nothing (d[k][k] = 0), so skipping it or not gives the same matrix.
// On x86-64 also built for AVX2, picked at load time where the CPU has it:
// four sums and minima per instruction instead of two (half the ordering's
// model on 116 portals). Additions and minima are exact IEEE operations, so
// either build gives the same matrix to the bit.
#if defined(__GNUC__) && defined(__x86_64__) && defined(__linux__) && !defined(__SANITIZE_ADDRESS__)
__attribute__((target_clones("avx2", "default")))
#endif
void closeOver(std::vector<double>& d, std::size_t n) {
  std::vector<double> row_k(n);
  for (std::size_t k = 0; k < n; ++k) {
    std::copy(d.begin() + std::ptrdiff_t(k * n), d.begin() + std::ptrdiff_t(k * n + n), row_k.begin());
    const double* __restrict dk = row_k.data();
    for (std::size_t a = 0; a < n; ++a) {
      const double dak = d[a * n + k];
      if (dak == kNoEdge || a == k) continue;
      double* __restrict da = &d[a * n];
      for (std::size_t b = 0; b < n; ++b) {
        const double via = dak + dk[b];
        da[b] = via < da[b] ? via : da[b];
      }
    }
  }
}

constexpr std::uint8_t kChain = 2;  // OrderModel::exact: the cost of a chain of known connections

using PathKey = std::array<int, 4>;  // from.i, from.j, to.i, to.j
PathKey keyOf(CellIndex a, CellIndex b) { return {a.i, a.j, b.i, b.j}; }

// Every connection planned by A* while building and solving the model, by
// its ends: the planner draws the tour's connections from here instead of
// searching them again (the same search gives the same path).
struct PathStore {
  std::map<PathKey, std::size_t> index;
  std::vector<ConnectingSegment> paths;
  void add(CellIndex from, CellIndex to, const std::vector<CellIndex>& between, double cost) {
    auto [it, fresh] = index.emplace(keyOf(from, to), paths.size());
    if (!fresh) return;
    ConnectingSegment c;
    c.from = from;
    c.to = to;
    c.cells = between;
    c.cost = cost;
    paths.push_back(std::move(c));
  }
  const ConnectingSegment* find(CellIndex from, CellIndex to) const {
    const auto it = index.find(keyOf(from, to));
    return it == index.end() ? nullptr : &paths[it->second];
  }
};

// A* for every pair `tour` uses whose cost is a guess (and, with `chains`,
// a chain); returns how many.
std::size_t planExactly(TourProblem& p, OrderModel& m, const Tour& tour, ConnectionPlanner& astar, bool chains,
                        PathStore& store) {
  std::vector<CellIndex> between;
  std::size_t fixed = 0;
  for (std::size_t k = 1; k < tour.order.size(); ++k) {
    const int a = p.clusters[std::size_t(tour.order[k - 1])][std::size_t(tour.option[k - 1])].exit;
    const int b = p.clusters[std::size_t(tour.order[k])][std::size_t(tour.option[k])].entry;
    const std::size_t ab = std::size_t(a) * p.portals + std::size_t(b);
    if (m.exact[ab] == 1 || (m.exact[ab] == kChain && !chains)) continue;
    double cost = 0;
    if (!astar.connect(m.cells[std::size_t(a)], m.cells[std::size_t(b)], between, cost))
      throw std::logic_error("optimizeOrder: two areas of one region are not connected");
    store.add(m.cells[std::size_t(a)], m.cells[std::size_t(b)], between, cost);
    p.cost[ab] = m.bound[ab] = cost;
    m.exact[ab] = 1;
    ++fixed;
  }
  return fixed;
}

// `astar` is made here and shared with optimizeOrder's exact pairs: each
// planner's state array is a fresh allocation, and its first touch (page
// faults) cost about as much as the searches on a paper-size grid.
OrderModel buildModel(const std::vector<InspectionSegment>& segments, const AreaDecomposition& areas,
                      const Traversability& grids, int region, const std::optional<CellIndex>& start,
                      const OrderSettings& settings, std::optional<ConnectionPlanner>& astar, PathStore& store) {
  OrderModel m;
  // Clusters: each area's segments of the region, in ascending j. An area
  // whose segments leave the region and come back (not seen, but cheap to
  // allow) gives one cluster per stretch, since the sweep cannot join them.
  for (const Area& a : areas.areas) {
    std::vector<int> run;
    for (int k : a.segments) {
      if (grids.regionAt(segments[std::size_t(k)].begin()) == region) {
        run.push_back(k);
      } else if (!run.empty()) {
        m.runs.push_back(std::move(run));
        run.clear();
      }
    }
    if (!run.empty()) m.runs.push_back(std::move(run));
  }
  const std::size_t n = m.runs.size();
  TourProblem& p = m.problem;
  p.clusters.resize(n);
  std::vector<int> portal_cluster;
  std::map<std::pair<int, int>, int> portal_of;  // cell -> portal, within one cluster's corners
  std::vector<std::array<int, 4>> corners(n);    // per cluster, per option's entry corner (2 * end + side)
  for (std::size_t c = 0; c < n; ++c) {
    portal_of.clear();
    for (int o = 0; o < 4; ++o) {
      const InspectionSegment& s = segments[std::size_t(optionEnd(o) == 0 ? m.runs[c].front() : m.runs[c].back())];
      const CellIndex cell = corner(s, optionSide(o));
      auto [it, fresh] = portal_of.emplace(std::make_pair(cell.i, cell.j), int(m.cells.size()));
      if (fresh) {
        m.cells.push_back(cell);
        portal_cluster.push_back(int(c));
      }
      corners[c][std::size_t(o)] = it->second;
    }
  }
  p.portals = m.cells.size();

  // The matrix. For the tests' oracle, one full search per corner: every
  // pair exact. Otherwise one search in all (joinNeighbours): neighbouring
  // corners joined by real paths, every other pair, for the solver, the
  // cheapest chain of those through other corners (Floyd-Warshall), so never
  // below the exact cost and consistent with the rest. The bound matrix
  // holds a lower bound per pair: the exact cost where known, else the A*'s
  // admissible row bound (every row between entered once at its weight).
  const std::size_t pp = p.portals * p.portals;
  p.cost.assign(pp, kNoEdge);
  m.exact.assign(pp, 0);
  m.bound.assign(pp, 0.0);
  {  // the search and its flood record freed before the A* planner is made
    MultiTargetSearch search(grids.geometry, grids.free);
    search.setTargets(m.cells, portal_cluster);
    MultiTargetSearch::Result r;
    if (settings.exact_matrix) {
      for (std::size_t a = 0; a < p.portals; ++a) {
        search.search(m.cells[a], portal_cluster[a], 0, r);
        ++m.stats.searches;
        m.stats.expanded += r.expanded;
        for (std::size_t b = 0; b < p.portals; ++b) {
          if (r.cost[b] == kNoEdge) throw std::logic_error("optimizeOrder: two areas of one region are not connected");
          p.cost[a * p.portals + b] = m.bound[a * p.portals + b] = r.cost[b];
          m.exact[a * p.portals + b] = 1;
        }
      }
    } else {
      m.stats.expanded += search.joinNeighbours(p.cost);
      m.stats.searches += 1;
      for (std::size_t a = 0; a < p.portals; ++a) p.cost[a * p.portals + a] = 0;
      closeOver(p.cost, p.portals);
      std::vector<double> prefix(std::size_t(grids.geometry.i_max) + 1, 0.0);
      for (int i = 0; i < grids.geometry.i_max; ++i)
        prefix[std::size_t(i) + 1] = prefix[std::size_t(i)] + 1.0 + std::fabs(std::cos(grids.geometry.theta(i)));
      for (std::size_t a = 0; a < p.portals; ++a)
        for (std::size_t b = 0; b < p.portals; ++b) {
          const CellIndex x = m.cells[a], y = m.cells[b];
          const double rows = x.i < y.i ? prefix[std::size_t(y.i) + 1] - prefix[std::size_t(x.i) + 1]
                                        : prefix[std::size_t(x.i)] - prefix[std::size_t(y.i)];
          const double di = std::abs(x.i - y.i), dj = std::abs(x.j - y.j);
          m.bound[a * p.portals + b] = a == b ? 0.0 : rows + dj - (2.0 - M_SQRT2) * std::min(di, dj);
          double& c = p.cost[a * p.portals + b];
          if (c == kNoEdge)  // joined by nothing: cannot happen within one region; keep the solver finite
            c = kGuess * (m.bound[a * p.portals + b] + 1.0);
          m.exact[a * p.portals + b] = a == b ? 1 : kChain;
        }
    }
    if (start) {
      search.search(*start, -1, 0, r);
      ++m.stats.searches;
      m.stats.expanded += r.expanded;
      p.start_cost = r.cost;
      for (double x : p.start_cost)
        if (x == std::numeric_limits<double>::infinity())
          throw std::logic_error("optimizeOrder: the start cannot reach an area of its region");
    }
  }
  // The A* planner after the flood: its per-cell state then reuses the
  // memory the flood's record gave back (first touches of fresh memory
  // were a third of the ordering's time at 10 M cells).
  astar.emplace(grids.geometry, grids.free);
  // Options and internal costs (A*, as the connections will be drawn).
  std::vector<int> order;
  std::vector<std::uint8_t> rev;
  std::vector<CellIndex> between;
  for (std::size_t c = 0; c < n; ++c) {
    const std::size_t runs = m.runs[c].size();
    for (int o = 0; o < 4; ++o) {
      TourOption& opt = p.clusters[c][std::size_t(o)];
      opt.entry = corners[c][std::size_t(o)];
      // Exit: the other end's corner, on the side the parity gives.
      const int exit_end = 1 - optionEnd(o), exit_side = optionSide(o) ^ int(runs & 1);
      opt.exit = corners[c][std::size_t(2 * exit_end + exit_side)];
      sweep(m.runs[c], o, order, rev);
      opt.internal = 0;
      for (std::size_t t = 0; t + 1 < order.size(); ++t) {
        double cost = 0;
        const CellIndex from = endOf(segments[std::size_t(order[t])], rev[t]);
        const CellIndex to = beginOf(segments[std::size_t(order[t + 1])], rev[t + 1]);
        if (!astar->connect(from, to, between, cost))
          throw std::logic_error("optimizeOrder: an area's segments are not connected");
        store.add(from, to, between, cost);
        opt.internal += cost;
      }
    }
  }

  m.stats.clusters = n;
  m.stats.free_start = !start;
  m.stats.portals = p.portals;
  return m;
}

}  // namespace

OrderModel buildOrderModel(const std::vector<InspectionSegment>& segments, const AreaDecomposition& areas,
                           const Traversability& grids, int region, const std::optional<CellIndex>& start,
                           const OrderSettings& settings) {
  std::optional<ConnectionPlanner> astar;
  PathStore store;
  return buildModel(segments, areas, grids, region, start, settings, astar, store);
}

OptimizedOrder optimizeOrder(const std::vector<InspectionSegment>& segments, const AreaDecomposition& areas,
                             const Traversability& grids, int region, const std::optional<CellIndex>& start,
                             const OrderSettings& settings) {
  std::optional<ConnectionPlanner> astar;
  PathStore store;
  OrderModel m = buildModel(segments, areas, grids, region, start, settings, astar, store);
  TourProblem& p = m.problem;
  OptimizedOrder out;
  out.stats = m.stats;
  out.reversed.assign(segments.size(), 0);
  if (p.clusters.empty()) return out;

  // Seed: Algorithm 1's order (clusters come in area order).
  std::vector<int> seed(p.clusters.size());
  for (std::size_t c = 0; c < seed.size(); ++c) seed[c] = int(c);
  Tour tour;
  TourReport report;
  for (;;) {
    TourSettings ts = settings.tour;
    if (out.stats.rounds > 0) ts.restarts = 0;  // improve the last tour, now with exact costs where it needed them
    ts.max_iterations = settings.tour.max_iterations > out.stats.iterations
                            ? settings.tour.max_iterations - out.stats.iterations
                            : 0;
    tour = solveTour(p, seed, ts, &report);
    ++out.stats.rounds;
    out.stats.iterations += report.iterations;
    out.stats.converged = report.converged;
    // Plan exactly every pair the tour uses whose cost is only a guess (a
    // chain is a real path: the exact cost can only make the tour cheaper,
    // so those wait for the last round).
    const std::size_t fixed = planExactly(p, m, tour, *astar, false, store);
    out.stats.exact_pairs += fixed;
    if (fixed == 0) break;
    seed = tour.order;
    if (out.stats.rounds >= settings.max_rounds) break;
  }
  // The chains the final tour uses, exactly: its cost is then that of the
  // connections the planner draws.
  out.stats.exact_pairs += planExactly(p, m, tour, *astar, true, store);
  tour.cost = tourCost(p, tour);
  out.stats.cost = tour.cost;
  TourProblem bounds = p;
  bounds.cost = m.bound;
  out.stats.lower_bound = tourLowerBound(bounds);

  std::vector<int> order;
  std::vector<std::uint8_t> rev;
  for (std::size_t k = 0; k < tour.order.size(); ++k) {
    sweep(m.runs[std::size_t(tour.order[k])], tour.option[k], order, rev);
    for (std::size_t t = 0; t < order.size(); ++t) {
      out.sequence.push_back(order[t]);
      out.reversed[std::size_t(order[t])] = rev[t];
    }
  }
  out.start = start ? *start : beginOf(segments[std::size_t(out.sequence.front())], out.reversed[std::size_t(out.sequence.front())] != 0);
  // The connections between consecutive segments of the sequence that were
  // planned above (all of them unless a pair's cost came from the exact
  // matrix's searches, which keep no paths).
  for (std::size_t k = 1; k < out.sequence.size(); ++k) {
    const int a = out.sequence[k - 1], b = out.sequence[k];
    const ConnectingSegment* c = store.find(endOf(segments[std::size_t(a)], out.reversed[std::size_t(a)] != 0),
                                            beginOf(segments[std::size_t(b)], out.reversed[std::size_t(b)] != 0));
    if (c) out.connections.push_back(*c);
  }
  return out;
}

}  // namespace climbcover
