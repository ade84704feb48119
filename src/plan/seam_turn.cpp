#include "climbcover/plan/seam_turn.hpp"

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <limits>
#include <optional>
#include <set>
#include <utility>

#include "climbcover/plan/sensor_footprint.hpp"
#include "climbcover/plan/traversability.hpp"

namespace climbcover {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Unswept pieces shorter than this are the sectors' rounding, not a strip
// left (coverage samples the skin every 0.03 m).
constexpr double kToleranceM = 0.02;

struct Move {
  int di = 0, dj = 0;
  bool valid = false;
};

Move moveBetween(CellIndex a, CellIndex b) { return {b.i - a.i, b.j - a.j, a != b}; }

class Runs {
 public:
  Runs(const std::vector<InspectionSegment>& s, const std::vector<BorderPass>& p) : segments_(s), passes_(p) {}
  int size(RunRef r) const {
    return r.border ? int(passes_[std::size_t(r.index)].cells.size()) : segments_[std::size_t(r.index)].cells();
  }
  CellIndex at(RunRef r, int m) const {
    return r.border ? passes_[std::size_t(r.index)].cells[std::size_t(m)] : segments_[std::size_t(r.index)].at(m);
  }

 private:
  const std::vector<InspectionSegment>& segments_;
  const std::vector<BorderPass>& passes_;
};

// A run's end on a seam row, with the moves the robot turns between there.
struct SeamEnd {
  std::size_t n = 0;   // route position
  bool first = false;  // the run's first cell (else its last)
  CellIndex cell;
  Move in, out;
  unsigned sides = 0;  // kPlusZ | kMinusZ: what its turn sweeps
};
constexpr unsigned kPlusZ = 1, kMinusZ = 2;

double wrap(double a) {  // into (-pi, pi]
  while (a > kPi) a -= 2 * kPi;
  while (a <= -kPi) a += 2 * kPi;
  return a;
}

// Which seam-side quarter discs a turn in place at cell k sweeps, from the
// heading of `in` to that of `out`. The line is across the heading and
// undirected, so turning by delta it sweeps the directions phi + t delta
// (mod pi), t in [0, 1]; a side is swept when every direction of its
// quarter (from the seam's direction to that of +z or -z) is.
unsigned sweptSides(const SensorFootprint& f, std::size_t k, bool seam_at_plus_theta, Move in, Move out) {
  if (!in.valid || !out.valid) return 0;  // the path's first or last cell: no turn
  const double rm = f.rowMetres(k), cm = f.columnMetres(k);
  const double a_in = std::atan2(in.dj * cm, in.di * rm), a_out = std::atan2(out.dj * cm, out.di * rm);
  const double delta = wrap(a_out - a_in);
  if (std::abs(delta) >= kPi - 1e-6) return kPlusZ | kMinusZ;
  const double phi = a_in + kPi / 2;
  const double seam = seam_at_plus_theta ? 0 : kPi;
  unsigned sides = 0;
  for (const auto& [side, toward] : {std::pair{kPlusZ, kPi / 2}, std::pair{kMinusZ, -kPi / 2}}) {
    const double span = wrap(toward - seam);
    bool all = true;
    for (int m = 0; m < 8 && all; ++m) {
      const double alpha = seam + span * (m + 0.5) / 8;
      double t = std::fmod((alpha - phi) * (delta >= 0 ? 1 : -1), kPi);
      if (t < 0) t += kPi;
      all = t <= std::abs(delta) + 1e-9;
    }
    if (all) sides |= side;
  }
  return sides;
}

class SeamModel {
 public:
  SeamModel(const Traversability& grids, const SensorFootprint& f, const Runs& runs, const std::vector<RunRef>& route,
            const std::vector<ConnectingSegment>& connections)
      : g_(grids.geometry), grids_(grids), f_(f), runs_(runs), route_(route), connections_(connections) {
    if (g_.i_max < 2) return;
    for (std::size_t n = 0; n < route.size(); ++n) collect(n);
    gaps();
  }
  const std::vector<SeamEnd>& ends() const { return ends_; }
  const std::vector<SeamGap>& found() const { return gaps_; }
  double along(int j) const { return f_.meridian(g_.index(0, j)); }  // the seam's own coordinate

 private:
  bool onSeam(CellIndex c) const { return c.i == 0 || c.i == g_.i_max - 1; }

  void collect(std::size_t n) {
    const RunRef r = route_[n];
    const int size = runs_.size(r);
    const CellIndex b = runs_.at(r, 0), e = runs_.at(r, size - 1);
    const ConnectingSegment& into = connections_[n];
    Move in_b;
    if (!into.cells.empty()) in_b = moveBetween(into.cells.back(), b);
    else in_b = moveBetween(into.from, b);  // invalid when the path starts on b
    Move out_e;
    if (n + 1 < route_.size()) {
      const ConnectingSegment& next = connections_[n + 1];
      out_e = moveBetween(e, next.cells.empty() ? next.to : next.cells.front());
    }
    const Move out_b = size >= 2 ? moveBetween(b, runs_.at(r, 1)) : out_e;
    const Move in_e = size >= 2 ? moveBetween(runs_.at(r, size - 2), e) : in_b;
    if (onSeam(b)) add({n, true, b, in_b, out_b});
    if (size >= 2 && onSeam(e)) add({n, false, e, in_e, out_e});
    // A leg across the columns near the seam sweeps the strip itself where
    // its line, across the heading, reaches past the strip's far edge. Only
    // border passes have such legs (segments run along theta).
    for (int m = 0; r.border && m + 1 < size; ++m) {
      const CellIndex c = runs_.at(r, m), d = runs_.at(r, m + 1);
      if (c.j == d.j) continue;
      const std::size_t k = g_.index(c);
      const double rm = f_.rowMetres(k), cm = f_.columnMetres(k);
      const double across = f_.width() / 2 * cm / std::hypot(rm * (d.i - c.i), cm * (d.j - c.j));
      const auto depth = [&](CellIndex x) { return (std::min(x.i, g_.i_max - 1 - x.i) + 1) * rm; };
      if (std::max(depth(c), depth(d)) <= across + 1e-9)
        swept_.push_back({along(std::min(c.j, d.j)), along(std::max(c.j, d.j))});
    }
  }

  void add(SeamEnd end) {
    const std::size_t k = g_.index(end.cell);
    end.sides = sweptSides(f_, k, end.cell.i == g_.i_max - 1, end.in, end.out);
    const double half = f_.width() / 2, rm = f_.rowMetres(k);
    const double reach = std::sqrt(std::max(0.0, half * half - rm * rm));
    const double z = along(end.cell.j);
    if (end.sides & kPlusZ) swept_.push_back({z, z + reach});
    if (end.sides & kMinusZ) swept_.push_back({z - reach, z});
    ends_.push_back(end);
  }

  // Between neighbouring columns with a seam end, where the strip is free
  // skin on both sides of the seam and narrower than the sensor (wider, a
  // run's travel or an obstacle lies between): the longest piece no sweep
  // reaches.
  void gaps() {
    std::vector<int> columns;
    for (const SeamEnd& e : ends_) columns.push_back(e.cell.j);
    std::sort(columns.begin(), columns.end());
    columns.erase(std::unique(columns.begin(), columns.end()), columns.end());
    std::sort(swept_.begin(), swept_.end());
    std::vector<std::pair<double, double>> merged;
    for (const auto& s : swept_) {
      if (!merged.empty() && s.first <= merged.back().second) merged.back().second = std::max(merged.back().second, s.second);
      else merged.push_back(s);
    }
    for (std::size_t c = 0; c + 1 < columns.size(); ++c) {
      const int a = columns[c], b = columns[c + 1];
      const double lo = along(a), hi = along(b);
      if (hi - lo > f_.width()) continue;
      bool open = true;
      for (int j = a; j <= b && open; ++j) open = grids_.isFree(0, j) && grids_.isFree(g_.i_max - 1, j);
      if (!open) continue;
      double longest = 0, at = lo;
      auto it = std::upper_bound(merged.begin(), merged.end(), std::pair{lo, std::numeric_limits<double>::infinity()});
      if (it != merged.begin() && std::prev(it)->second > at) at = std::prev(it)->second;
      for (; it != merged.end() && it->first < hi && at < hi; ++it) {
        longest = std::max(longest, it->first - at);
        at = std::max(at, it->second);
      }
      longest = std::max(longest, hi - at);
      if (longest > kToleranceM) gaps_.push_back({a, b, longest});
    }
  }

  const GridGeometry& g_;
  const Traversability& grids_;
  const SensorFootprint& f_;
  const Runs& runs_;
  const std::vector<RunRef>& route_;
  const std::vector<ConnectingSegment>& connections_;
  std::vector<SeamEnd> ends_;
  std::vector<std::pair<double, double>> swept_;  // along the seam
  std::vector<SeamGap> gaps_;
};

}  // namespace

std::vector<SeamGap> seamGaps(const Traversability& grids, const SensorFootprint& footprint,
                              const std::vector<InspectionSegment>& segments, const std::vector<BorderPass>& passes,
                              const std::vector<RunRef>& route, const std::vector<ConnectingSegment>& connections) {
  const Runs runs(segments, passes);
  return SeamModel(grids, footprint, runs, route, connections).found();
}

SeamTurnReport addSeamTurns(const Traversability& grids, const SensorFootprint& footprint,
                            const std::vector<InspectionSegment>& segments, const std::vector<BorderPass>& passes,
                            const std::vector<RunRef>& route, std::vector<ConnectingSegment>& connections) {
  SeamTurnReport report;
  const Runs runs(segments, passes);
  std::optional<ConnectionPlanner> astar;
  std::set<std::pair<int, int>> hopeless;  // gaps no end beside could fix
  std::vector<CellIndex> between;
  // Connection n again, from the cell before the last run's end (back_out)
  // to the next run's second cell (back_in), A* between; false where the
  // turn cannot be had (the cells meet, so a waypoint would repeat).
  const auto rebuild = [&](ConnectingSegment& c, std::size_t n, ConnectionPlanner& search,
                           std::vector<CellIndex>& path) {
    CellIndex from = c.from, to = c.to;
    double cost = 0;
    if (c.back_out) {
      const RunRef r = route[n - 1];
      from = runs.at(r, runs.size(r) - 2);
      cost += search.stepCost(c.from, from);
    }
    if (c.back_in) {
      to = runs.at(route[n], 1);
      cost += search.stepCost(to, c.to);
    }
    if (from == c.to || to == c.from) return false;
    double middle = 0;
    if (from == to) {
      path.clear();
    } else if (!search.connect(from, to, path, middle)) {
      return false;
    }
    c.cells.clear();
    if (c.back_out) c.cells.push_back(from);
    c.cells.insert(c.cells.end(), path.begin(), path.end());
    if (c.back_in && to != from) c.cells.push_back(to);
    c.cost = cost + middle;
    return true;
  };
  // In rounds: a turn changes the moves at the two run ends its connection
  // joins, so within a round each connection is rewritten once and the
  // stretches beside those ends wait for the next round's model.
  std::vector<std::uint8_t> touched(connections.size());
  std::vector<int> dirty;  // columns whose sweeps a turn this round changed
  for (bool first_round = true;; first_round = false) {
    const SeamModel model(grids, footprint, runs, route, connections);
    if (first_round) report.gaps = model.found().size();
    std::fill(touched.begin(), touched.end(), 0);
    dirty.clear();
    std::size_t left = 0;
    bool changed = false, pending = false;
    for (const SeamGap& gap : model.found()) {
      if (hopeless.count({gap.column_low, gap.column_high})) {
        ++left;
        continue;
      }
      if (std::find_if(dirty.begin(), dirty.end(),
                       [&](int j) { return j == gap.column_low || j == gap.column_high; }) != dirty.end()) {
        pending = true;
        continue;
      }
      // The cheapest end beside the gap that can turn about: the run has a
      // second cell and its connection out (or in) does not turn there yet.
      double best = std::numeric_limits<double>::infinity();
      std::size_t best_n = 0;
      ConnectingSegment best_c;
      for (const SeamEnd& e : model.ends()) {
        const bool helps = (e.cell.j == gap.column_low && !(e.sides & kPlusZ)) ||
                           (e.cell.j == gap.column_high && !(e.sides & kMinusZ));
        if (!helps || runs.size(route[e.n]) < 2 || !e.in.valid || !e.out.valid) continue;
        const std::size_t n = e.first ? e.n : e.n + 1;  // the connection to rewrite
        const ConnectingSegment& old = connections[n];
        if (touched[n] || (e.first ? old.back_in : old.back_out)) continue;
        if (!astar) astar.emplace(grids.geometry, grids.free);
        ConnectingSegment c = old;
        (e.first ? c.back_in : c.back_out) = true;
        if (!rebuild(c, n, *astar, between)) continue;
        if (c.cost - old.cost < best) {
          best = c.cost - old.cost;
          best_n = n;
          best_c = std::move(c);
        }
      }
      if (!std::isfinite(best)) {
        hopeless.insert({gap.column_low, gap.column_high});
        ++left;
        continue;
      }
      connections[best_n] = std::move(best_c);
      touched[best_n] = 1;
      if (best_n > 0) dirty.push_back(runs.at(route[best_n - 1], runs.size(route[best_n - 1]) - 1).j);
      dirty.push_back(runs.at(route[best_n], 0).j);
      report.added_cost += best;
      ++report.turns;
      changed = true;
    }
    if (!changed && !pending) {
      report.left = left;
      return report;
    }
  }
}

}  // namespace climbcover
