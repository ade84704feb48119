#include "climbcover/plan/route_polish.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <functional>
#include <type_traits>
#include <unordered_map>

#include "climbcover/plan/exit_costs.hpp"
#include "frontier_heap.hpp"

namespace climbcover {

namespace {

constexpr double kNoPath = std::numeric_limits<double>::infinity();  // unknown or unreachable

// The route as the polish sees it: per position the run, whether it is
// travelled against its stored direction, and its entry and exit cells;
// per junction p -> p+1 the A* cost forwards and walked backwards (entry of
// p+1 to exit of p: what the junction costs once a 2-opt reverses both).
class Polisher {
 public:
  Polisher(const GridGeometry& g, const std::vector<std::uint8_t>& free, CellIndex start,
           std::vector<InspectionSegment>& segments, std::vector<BorderPass>& passes, std::vector<RunRef>& route,
           const RoutePolishSettings& settings)
      : g_(g), free_(free), start_(start), segments_(segments), passes_(passes), route_(route),
        flip_(route.size(), 0), settings_(settings) {}

  // A* paths found before the polish: known, and exact.
  void seed(const std::vector<ConnectingSegment>& searched) {
    for (const ConnectingSegment& c : searched) known_.emplace(key(c.from, c.to), Path{c.cost, true, c.cells});
  }

  RoutePolishReport run(std::vector<ConnectingSegment>& planned) {
    nearEnds();
    // After the flood, whose record it then reuses (fresh memory's first
    // touch costs more than the searches at 10 M cells).
    astar_.emplace(g_, free_);
    rebuild(0);
    report_.cost_before = total();
    for (; report_.rounds < settings_.max_rounds && !exhausted(); ++report_.rounds) {
      const std::size_t moves = report_.two_opt_moves + report_.or_opt_moves + report_.orientation_moves;
      orient();
      twoOpt();
      orOpt();
      if (report_.two_opt_moves + report_.or_opt_moves + report_.orientation_moves == moves) break;
    }
    if (report_.rounds == settings_.max_rounds || exhausted()) report_.converged = false;
    report_.cost_after = total();
    apply(planned);
    return report_;
  }

 private:
  // A known way a -> b: the A* path (exact, with its cells), or the cost of
  // a real path that may cost a little more (an A* path walked backwards).
  struct Path {
    double cost = kNoPath;
    bool exact = false;
    std::vector<CellIndex> cells;
  };
  struct Near {
    int end;
    double cost;
  };

  bool exhausted() const {
    return report_.searches >= settings_.max_searches ||
           report_.two_opt_moves + report_.or_opt_moves + report_.orientation_moves >=
               settings_.max_moves_per_run * route_.size();
  }

  CellIndex runBegin(RunRef r) const { return climbcover::runBegin(segments_, passes_, r); }
  CellIndex runEnd(RunRef r) const { return climbcover::runEnd(segments_, passes_, r); }
  std::uint64_t key(CellIndex a, CellIndex b) const {
    return std::uint64_t(g_.index(a)) * std::uint64_t(g_.cells()) + std::uint64_t(g_.index(b));
  }

  // Candidate costs between run ends near each other: one search in all
  // (MultiTargetSearch::joinNeighbours joins neighbouring ends by real
  // paths) and, for ends a few joins apart, the cheapest chain of joins.
  // Each is the cost of a real path, so at least the A* cost: a move that
  // gains by these gains at least as much once the connections are drawn.
  // The runs never change their cells during the polish, so the ends (and
  // their ids) are fixed.
  void nearEnds() {
    std::vector<CellIndex> cells;
    cells.reserve(2 * route_.size());
    for (const RunRef& r : route_) cells.push_back(runBegin(r)), cells.push_back(runEnd(r));
    std::sort(cells.begin(), cells.end(), [](CellIndex a, CellIndex b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
    cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
    const auto id = [&](CellIndex c) {
      return int(std::lower_bound(cells.begin(), cells.end(), c,
                                  [](CellIndex a, CellIndex b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }) -
                 cells.begin());
    };
    begin_id_.resize(route_.size());
    end_id_.resize(route_.size());
    for (std::size_t p = 0; p < route_.size(); ++p) begin_id_[p] = id(runBegin(route_[p])), end_id_[p] = id(runEnd(route_[p]));
    MultiTargetSearch search(g_, free_);
    search.setTargets(cells, std::vector<int>(cells.size(), 0));
    std::vector<MultiTargetSearch::Join> joins;
    search.joinNeighbours(joins);
    std::vector<std::size_t> first(cells.size() + 1, 0);
    for (const auto& j : joins) ++first[std::size_t(j.from) + 1];
    for (std::size_t t = 0; t < cells.size(); ++t) first[t + 1] += first[t];
    // Per end, the near_ends cheapest others by chains of joins (a Dijkstra on
    // the join graph, stopped after near_ends), sorted by end for lookup; and
    // the same lists inverted (who reaches this end cheaply).
    near_.assign(cells.size(), {});
    near_to_.assign(cells.size(), {});
    std::vector<double> dist(cells.size(), kNoPath);
    std::vector<int> touched;
    touched.reserve(64);
    // The frontier, cheapest first, ties to the lower end: a total order,
    // so the ends settled (and their costs) do not depend on how the heap
    // keeps them. Indexed, with decrease-key: each end is in it once, so no
    // stale entries to push and pop (frontier_heap.hpp).
    detail::FrontierHeap heap(dist);
    std::vector<std::size_t> reached(cells.size(), 0);
    for (std::size_t src = 0; src < cells.size(); ++src) {
      std::vector<Near>& mine = near_[src];
      mine.reserve(settings_.near_ends);
      dist[src] = 0;
      touched.assign(1, int(src));
      heap.push(int(src));
      while (!heap.empty() && mine.size() < settings_.near_ends) {
        const int at = heap.pop();
        const double d0 = dist[std::size_t(at)];
        if (at != int(src)) mine.push_back({at, d0});
        for (std::size_t k = first[std::size_t(at)]; k < first[std::size_t(at) + 1]; ++k) {
          const MultiTargetSearch::Join& j = joins[k];
          const double d = d0 + j.cost;
          double& dj = dist[std::size_t(j.to)];
          if (d < dj) {  // never a settled end: its cost is at most d0
            const bool fresh = dj == kNoPath;
            dj = d;
            if (fresh) {
              touched.push_back(j.to);
              heap.push(j.to);
            } else {
              heap.decreased(j.to);
            }
          }
        }
      }
      heap.clear();
      for (int t : touched) dist[std::size_t(t)] = kNoPath;
      for (const Near& n : mine) ++reached[std::size_t(n.end)];
      std::sort(mine.begin(), mine.end(), [](const Near& a, const Near& b) { return a.end < b.end; });
    }
    // Inverted: per end, the sources that reach it, in ascending order.
    for (std::size_t e = 0; e < cells.size(); ++e) near_to_[e].reserve(reached[e]);
    for (std::size_t src = 0; src < cells.size(); ++src)
      for (const Near& n : near_[src]) near_to_[std::size_t(n.end)].push_back({int(src), n.cost});
    // Where each end is a run's exit (rebuild keeps it current; an end that
    // is two runs' exits keeps one, and every use checks it).
    exit_at_.assign(cells.size(), -1);
  }

  // The chain cost from end a to end b, +infinity when b is not among a's
  // near ends (too far apart to be worth a move).
  double chain(int a, int b) const {
    if (a == b) return 0.0;
    const std::vector<Near>& v = near_[std::size_t(a)];
    const auto it = std::lower_bound(v.begin(), v.end(), b, [](const Near& n, int e) { return n.end < e; });
    return it != v.end() && it->end == b ? it->cost : kNoPath;
  }

  // A path for a junction of the route: the one known, unless the chain
  // estimate `estimate` (what a move counted on) is cheaper, then A*, which
  // is never dearer than either. So every move's gain is real.
  const Path& pathFor(CellIndex a, CellIndex b, double estimate = kNoPath) {
    static const Path kZero{0.0, true, {}};
    if (a == b) return kZero;
    auto it = known_.find(key(a, b));
    if (it != known_.end() && (it->second.exact || it->second.cost <= estimate)) return it->second;
    Path p;
    ++report_.searches;
    p.exact = astar_->connect(a, b, p.cells, p.cost);
    if (!p.exact) p.cost = kNoPath;  // not reachable: never the case within a region
    if (it != known_.end()) return it->second = std::move(p);
    return known_.emplace(key(a, b), std::move(p)).first->second;
  }

  // The junction b -> a as path a -> b walked backwards (a real path; the
  // A* one may be a little cheaper: a step costs the weight of the cell it
  // enters), unless a path b -> a is known. Only its cost is kept: the
  // planner is handed A* paths alone (apply), so a walked path's cells are
  // never used.
  double backwards(CellIndex a, CellIndex b, const Path& forward) {
    if (a == b) return 0.0;
    const auto it = known_.find(key(b, a));
    if (it != known_.end()) return it->second.cost;
    // A walked path came from a known path the other way, found above; only
    // an A* path has cells to walk.
    if (!forward.exact) return kNoPath;
    Path p;
    p.cost = 0;
    CellIndex here = b;
    for (auto c = forward.cells.rbegin(); c != forward.cells.rend(); ++c) p.cost += astar_->stepCost(here, *c), here = *c;
    p.cost += astar_->stepCost(here, a);
    return known_.emplace(key(b, a), std::move(p)).first->second.cost;
  }

  CellIndex cellIn(std::size_t p) const { return flip_[p] ? runEnd(route_[p]) : runBegin(route_[p]); }
  CellIndex cellOut(std::size_t p) const { return flip_[p] ? runBegin(route_[p]) : runEnd(route_[p]); }
  int idIn(std::size_t p) const { return flip_[p] ? end_id_[p] : begin_id_[p]; }
  int idOut(std::size_t p) const { return flip_[p] ? begin_id_[p] : end_id_[p]; }

  // Junction costs and the ends' positions from position `lo` on (the
  // positions before it are unchanged).
  void rebuild(std::size_t lo) {
    const std::size_t n = route_.size();
    fwd_.resize(n, 0.0);
    bwd_.resize(n, 0.0);
    for (std::size_t p = lo == 0 ? 0 : lo - 1; p + 1 < n; ++p) {
      const Path& f = pathFor(cellOut(p), cellIn(p + 1), chain(idOut(p), idIn(p + 1)));
      fwd_[p] = f.cost;
      bwd_[p] = backwards(cellOut(p), cellIn(p + 1), f);
    }
    // prefix_[p] = sum over junctions q < p of (bwd - fwd): what reversing
    // the junctions between two positions changes.
    // Junction lo - 1 changed too, so from prefix_[lo - 1] on.
    prefix_.resize(n + 1, 0.0);
    for (std::size_t p = lo == 0 ? 0 : lo - 1; p < n; ++p)
      prefix_[p + 1] = prefix_[p] + (p + 1 < n ? bwd_[p] - fwd_[p] : 0.0);
    for (std::size_t p = lo; p < n; ++p) exit_at_[std::size_t(idOut(p))] = int(p);
  }

  double total() {
    double t = route_.empty() ? 0.0 : pathFor(start_, cellIn(0)).cost;
    for (std::size_t p = 0; p + 1 < route_.size(); ++p) t += fwd_[p];
    return t;
  }

  static bool gains(double now, double before) { return now < before - 1e-9 * (1 + std::abs(before)); }

  // The order fixed, each run's direction chosen (all but the first): a
  // dynamic programme over the two directions per run, a junction costing
  // what it costs now where neither run turns, else its chain estimate.
  // This is the move 2-opt lacks: two neighbouring runs turned round in
  // place (a 2-opt turns them and swaps them).
  void orient() {
    const std::size_t n = route_.size();
    if (n < 2 || exhausted()) return;
    const auto junction = [&](std::size_t p, int rp, int rq) {
      if (!rp && !rq) return fwd_[p];
      return chain(rp ? idIn(p) : idOut(p), rq ? idOut(p + 1) : idIn(p + 1));
    };
    std::vector<std::array<double, 2>> dp(n);
    std::vector<std::array<std::uint8_t, 2>> from(n);
    dp[0] = {0.0, kNoPath};  // the first run keeps its direction
    for (std::size_t p = 1; p < n; ++p)
      for (int r = 0; r < 2; ++r) {
        dp[p][std::size_t(r)] = kNoPath;
        for (int q = 0; q < 2; ++q) {
          const double c = dp[p - 1][std::size_t(q)] + junction(p - 1, q, r);
          if (c < dp[p][std::size_t(r)]) dp[p][std::size_t(r)] = c, from[p][std::size_t(r)] = std::uint8_t(q);
        }
      }
    double now = 0;
    for (std::size_t p = 0; p + 1 < n; ++p) now += fwd_[p];
    int r = dp[n - 1][1] < dp[n - 1][0] ? 1 : 0;
    if (!gains(dp[n - 1][std::size_t(r)], now)) return;
    std::size_t lo = n;
    for (std::size_t p = n - 1; p > 0; --p) {
      if (r) flip_[p] ^= 1, lo = p;
      r = from[p][std::size_t(r)];
    }
    ++report_.orientation_moves;
    rebuild(lo);
  }

  // Reverse positions s..e (s >= 1) where that shortens the route: the new
  // junction out(s-1) -> out(e) must join near ends, so e is looked up from
  // the ends near out(s-1) rather than tried for every position.
  void twoOpt() {
    const std::size_t n = route_.size();
    for (std::size_t s = 1; s < n && !exhausted(); ++s) {
      for (std::size_t k = 0; k < near_[std::size_t(idOut(s - 1))].size() && !exhausted(); ++k) {
        const Near cand = near_[std::size_t(idOut(s - 1))][k];
        const int at = exit_at_[std::size_t(cand.end)];
        if (at < int(s) || idOut(std::size_t(at)) != cand.end) continue;
        const std::size_t e = std::size_t(at);
        const bool next = e + 1 < n;
        const double old = fwd_[s - 1] + (next ? fwd_[e] : 0.0);
        const double inner = prefix_[e] - prefix_[s];
        if (!gains(cand.cost + inner, old)) continue;
        const double c2 = next ? chain(idIn(s), idIn(e + 1)) : 0.0;
        if (!gains(cand.cost + c2 + inner, old)) continue;
        std::reverse(route_.begin() + std::ptrdiff_t(s), route_.begin() + std::ptrdiff_t(e + 1));
        std::reverse(flip_.begin() + std::ptrdiff_t(s), flip_.begin() + std::ptrdiff_t(e + 1));
        std::reverse(begin_id_.begin() + std::ptrdiff_t(s), begin_id_.begin() + std::ptrdiff_t(e + 1));
        std::reverse(end_id_.begin() + std::ptrdiff_t(s), end_id_.begin() + std::ptrdiff_t(e + 1));
        for (std::size_t p = s; p <= e; ++p) flip_[p] ^= 1;
        ++report_.two_opt_moves;
        rebuild(s);
        k = std::size_t(-1);  // out(s-1) is the same end; its candidates again
      }
    }
  }

  // Move a block of 1-3 runs (not the first) elsewhere, either way round,
  // after a run whose exit is near the block's new entry.
  void orOpt() {
    for (std::size_t len = 1; len <= 3; ++len) {
      for (std::size_t s = 1; s + len <= route_.size() && !exhausted(); ++s) {
        const std::size_t n = route_.size(), e = s + len - 1;  // block s..e
        const bool after = e + 1 < n;
        // What taking the block out saves.
        const double join = after ? chain(idOut(s - 1), idIn(e + 1)) : 0.0;
        const double saved = fwd_[s - 1] + (after ? fwd_[e] : 0.0) - join;
        if (!(saved > 1e-9)) continue;
        double inner_f = 0, inner_b = 0;
        for (std::size_t p = s; p < e; ++p) inner_f += fwd_[p], inner_b += bwd_[p];
        bool moved = false;
        for (int reversed = 0; reversed < 2 && !moved; ++reversed) {
          const int bin = reversed ? idOut(e) : idIn(s), bout = reversed ? idIn(s) : idOut(e);
          const double extra = (reversed ? inner_b : inner_f) - inner_f;
          for (const Near& cand : near_to_[std::size_t(bin)]) {
            // Insert between positions t-1 and t (t outside s..e+1).
            const int prev = exit_at_[std::size_t(cand.end)];
            if (prev < 0 || idOut(std::size_t(prev)) != cand.end) continue;
            const std::size_t t = std::size_t(prev) + 1;
            if (t >= s && t <= e + 1) continue;
            const bool has_to = t < n;
            const double old = has_to ? fwd_[t - 1] : 0.0;
            if (!gains(cand.cost + extra - old, saved)) continue;
            const double c_out = has_to ? chain(bout, idIn(t)) : 0.0;
            if (!gains(cand.cost + c_out + extra - old, saved)) continue;
            move(s, e, t, reversed != 0);
            ++report_.or_opt_moves;
            moved = true;
            break;
          }
        }
      }
    }
  }

  // Block s..e moved to between positions t-1 and t.
  void move(std::size_t s, std::size_t e, std::size_t t, bool reversed) {
    const std::size_t len = e - s + 1;
    const auto shift = [&](auto& v) {
      using V = std::decay_t<decltype(v)>;
      V block(v.begin() + std::ptrdiff_t(s), v.begin() + std::ptrdiff_t(e + 1));
      if (reversed) std::reverse(block.begin(), block.end());
      v.erase(v.begin() + std::ptrdiff_t(s), v.begin() + std::ptrdiff_t(e + 1));
      const std::size_t at = t > e ? t - len : t;
      v.insert(v.begin() + std::ptrdiff_t(at), block.begin(), block.end());
    };
    shift(route_);
    shift(flip_);
    shift(begin_id_);
    shift(end_id_);
    const std::size_t lo = std::min(s, t > e ? t - len : t);
    if (reversed)
      for (std::size_t p = 0; p < len; ++p) flip_[(t > e ? t - len : t) + p] ^= 1;
    rebuild(lo);
  }

  // Turns the flipped runs round and hands out the connections.
  void apply(std::vector<ConnectingSegment>& planned) {
    for (std::size_t p = 0; p < route_.size(); ++p) {
      if (!flip_[p]) continue;
      const RunRef& r = route_[p];
      if (r.border) {
        std::vector<CellIndex>& c = passes_[std::size_t(r.index)].cells;
        std::reverse(c.begin(), c.end());
      } else {
        segments_[std::size_t(r.index)].reversed = !segments_[std::size_t(r.index)].reversed;
      }
    }
    planned.clear();
    for (std::size_t p = 0; p + 1 < route_.size(); ++p) {
      const CellIndex a = runEnd(route_[p]), b = runBegin(route_[p + 1]);  // the runs are turned round now
      const auto it = known_.find(key(a, b));
      if (a == b || it == known_.end() || !it->second.exact) continue;  // the planner searches the rest
      ConnectingSegment c;
      c.from = a;
      c.to = b;
      c.cells = it->second.cells;
      c.cost = it->second.cost;
      planned.push_back(std::move(c));
    }
  }

  const GridGeometry& g_;
  const std::vector<std::uint8_t>& free_;
  std::optional<ConnectionPlanner> astar_;  // made by run(), after nearEnds()
  CellIndex start_;
  std::vector<InspectionSegment>& segments_;
  std::vector<BorderPass>& passes_;
  std::vector<RunRef>& route_;
  std::vector<std::uint8_t> flip_;
  std::vector<int> begin_id_, end_id_;  // per position: the end ids of its run's begin and end cells
  RoutePolishSettings settings_;
  RoutePolishReport report_;
  std::vector<double> fwd_, bwd_, prefix_;
  std::unordered_map<std::uint64_t, Path> known_;  // paths by (from, to)
  std::vector<std::vector<Near>> near_, near_to_;  // per end: the ends near it, and those it is near
  std::vector<int> exit_at_;                       // per end: the position whose exit it is
};

}  // namespace

RoutePolishReport polishRoute(const GridGeometry& geometry, const std::vector<std::uint8_t>& free, CellIndex start,
                              std::vector<InspectionSegment>& segments, std::vector<BorderPass>& passes,
                              std::vector<RunRef>& route, std::vector<ConnectingSegment>& planned,
                              const RoutePolishSettings& settings, const std::vector<ConnectingSegment>& searched) {
  if (route.size() < 3) {
    planned.clear();
    return {};
  }
  Polisher polisher(geometry, free, start, segments, passes, route, settings);
  polisher.seed(searched);
  return polisher.run(planned);
}

}  // namespace climbcover
