#include "climbcover/plan/planner.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <exception>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>

#include "climbcover/core/error.hpp"
#include "large_buffer.hpp"
#include "sensor_stages.hpp"

namespace climbcover {
namespace {

using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

std::string cellText(CellIndex c) { return std::to_string(c.i) + "," + std::to_string(c.j); }

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void checkGeometry(const GridGeometry& g) {
  if (g.i_max < 1 || g.j_max < 1) throw InputError("assets", "the grid is empty");
  if (!(g.dz > 0) || !std::isfinite(g.dz)) throw InputError("assets", "dz must be a positive number of metres");
  if (!(g.dtheta > 0) || !std::isfinite(g.dtheta)) throw InputError("assets", "dtheta must be positive");
}

CellIndex runBegin(const Plan& p, RunRef r) { return climbcover::runBegin(p.segments, p.borders, r); }
CellIndex runEnd(const Plan& p, RunRef r) { return climbcover::runEnd(p.segments, p.borders, r); }
int runId(const Plan& p, RunRef r) { return r.border ? int(p.segments.size()) + r.index : r.index; }

// The connecting segments d_{k1,k2} along p.route. Their ends are fixed
// by the travel order (the start, then each run's end to the next one's
// beginning), so the searches are independent: threads take the next
// unplanned connection from a shared counter, each with its own planner.
// `known`: connections already planned (the optimised order's), reused
// where a connection has the same ends: A* gives the same path again.
void connectAll(Plan& p, unsigned threads, const std::vector<ConnectingSegment>& known) {
  const GridGeometry& g = p.grids.geometry;
  p.connections.assign(p.route.size(), {});
  CellIndex here = p.start;
  int previous = -1;
  for (std::size_t n = 0; n < p.route.size(); ++n) {
    const RunRef r = p.route[n];
    ConnectingSegment& c = p.connections[n];
    c.from_segment = previous;
    c.to_segment = runId(p, r);
    c.from = here;
    c.to = runBegin(p, r);
    here = runEnd(p, r);
    previous = c.to_segment;
  }
  std::vector<std::size_t> todo;  // connections still to search
  {
    const auto key = [](const ConnectingSegment& c) { return std::array<int, 4>{c.from.i, c.from.j, c.to.i, c.to.j}; };
    std::vector<std::pair<std::array<int, 4>, std::size_t>> sorted;
    for (std::size_t k = 0; k < known.size(); ++k) sorted.push_back({key(known[k]), k});
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t n = 0; n < p.connections.size(); ++n) {
      ConnectingSegment& c = p.connections[n];
      const auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(key(c), std::size_t(0)));
      if (c.from != c.to && it != sorted.end() && it->first == key(c)) {
        c.cells = known[it->second].cells;
        c.cost = known[it->second].cost;
      } else {
        todo.push_back(n);
      }
    }
  }
  // Two threads only where the searches outweigh a second planner: each
  // thread's planner first writes a state of the whole grid (160 MB at 10 M
  // cells, ~0.1 s). After the optimized order the searches left are short
  // (on wide10M 1 173, 833 of them to a neighbouring cell, 7.8 k cells of
  // Chebyshev distance in all: one thread 143-171 ms, two 400-500 ms); after
  // `--order areas` they cross the grid (2 817, 180 k cells), where two
  // threads pay. The measure is the searches' total distance against the
  // grid's span. Same connections either way: each search is independent.
  constexpr std::size_t kParallelCells = 1'000'000;
  if (threads == 0) {
    double span = 0;
    for (std::size_t t : todo) {
      const ConnectingSegment& c = p.connections[t];
      span += std::max(std::abs(c.from.i - c.to.i), std::abs(c.from.j - c.to.j));
    }
    threads = g.cells() >= kParallelCells && span >= 4.0 * (g.i_max + g.j_max) ? 2 : 1;
  }
  threads = unsigned(std::min<std::size_t>(threads, todo.size()));
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::atomic<bool> failed{false};
  const auto work = [&](std::exception_ptr& error) {
    try {
      ConnectionPlanner astar(g, p.grids.free);
      std::vector<CellIndex> between;
      while (!failed) {
        const std::size_t t = next.fetch_add(1);
        if (t >= todo.size()) break;
        ConnectingSegment& c = p.connections[todo[t]];
        if (!astar.connect(c.from, c.to, between, c.cost))  // same region: cannot happen
          throw std::logic_error("plan: no connection between cells of one region");
        c.cells = between;
      }
    } catch (...) {
      error = std::current_exception();
      failed = true;
    }
  };
  std::vector<std::exception_ptr> errors(threads);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work, std::ref(errors[t]));
  if (threads > 0) work(errors[0]);
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace

std::string_view name(PlanOrder order) {
  switch (order) {
    case PlanOrder::areas:
      return "areas";
    case PlanOrder::none:
      return "none";
    case PlanOrder::optimized:
      return "optimized";
  }
  return "unknown";
}

std::optional<PlanOrder> parsePlanOrder(std::string_view text) {
  for (PlanOrder o : {PlanOrder::areas, PlanOrder::none, PlanOrder::optimized})
    if (text == name(o)) return o;
  return std::nullopt;
}

std::string_view name(PlanSpacing spacing) {
  switch (spacing) {
    case PlanSpacing::sensor:
      return "sensor";
    case PlanSpacing::paper:
      return "paper";
  }
  return "unknown";
}

std::optional<PlanSpacing> parsePlanSpacing(std::string_view text) {
  for (PlanSpacing s : {PlanSpacing::sensor, PlanSpacing::paper})
    if (text == name(s)) return s;
  return std::nullopt;
}

int resolveDeltaJ(const PlannerSettings& s, const GridGeometry& g) {
  checkGeometry(g);
  if (s.spacing == PlanSpacing::sensor && !s.delta_j) {
    if (!(s.sensor_width > 0) || !std::isfinite(s.sensor_width))
      throw InputError("--sensor-width " + number(s.sensor_width), "the sensor width must be a positive length in metres");
    if (!(s.overlap >= 0) || !(s.overlap < s.sensor_width))
      throw InputError("--overlap " + number(s.overlap),
                       "must be at least 0 and less than the sensor width (" + number(s.sensor_width) + " m)");
    if (!(s.clearance >= 0) || !std::isfinite(s.clearance))
      throw InputError("--clearance " + number(s.clearance), "must be a distance in metres, 0 or more");
    return int(std::min(double(g.j_max), std::floor(s.sensor_width / (2.0 * g.dz))));
  }
  int dj = 0;
  std::string option;
  if (s.delta_j) {
    dj = *s.delta_j;
    option = "--delta-j " + std::to_string(dj);
    if (dj < 1) throw InputError(option, "delta_j must be at least 1 cell");
  } else {
    if (!(s.sensor_width > 0) || !std::isfinite(s.sensor_width))
      throw InputError("--sensor-width " + number(s.sensor_width), "the sensor width must be a positive length in metres");
    const double cells = std::floor(s.sensor_width / (2.0 * g.dz));
    option = "--sensor-width " + number(s.sensor_width);
    if (cells < 1)
      throw InputError(option, "gives delta_j = floor(" + number(s.sensor_width) + " / (2 x " + number(g.dz) +
                                   " m)) = 0 cells; use a wider sensor, --delta-j 1, or a grid with smaller dz");
    dj = cells > double(g.j_max) ? g.j_max + 1 : int(cells);
  }
  // The sensor line spans 2 delta_j + 1 columns; wider than the grid there
  // is nothing to plan (and the dilation would swallow every cell).
  if (2 * std::int64_t(dj) + 1 > std::int64_t(g.j_max))
    throw InputError(option, "the sensor (2 x delta_j + 1 = " + std::to_string(2 * std::int64_t(dj) + 1) +
                                 " columns) is wider than the grid (" + std::to_string(g.j_max) + " columns)");
  return dj;
}

CoverageCounts coverage(const Traversability& t, const std::vector<Waypoint>& waypoints) {
  const GridGeometry& g = t.geometry;
  const int dj = t.delta_j;
  std::vector<std::uint8_t> inspected;
  detail::assignLarge(inspected, g.cells(), std::uint8_t(0));
  for (const Waypoint& w : waypoints)
    if (scans(w.kind)) inspected[g.index(w.cell)] = 1;
  CoverageCounts c;
  std::vector<int> previous(std::size_t(g.j_max));
  for (int i = 0; i < g.i_max; ++i) {
    const std::size_t row = g.index(i, 0);
    // Nearest inspected column on the left, then test the right on the way back.
    int last = -(1 << 30);
    for (int j = 0; j < g.j_max; ++j) {
      if (inspected[row + std::size_t(j)]) last = j;
      previous[std::size_t(j)] = last;
    }
    int next = 1 << 30;
    for (int j = g.j_max - 1; j >= 0; --j) {
      const std::size_t k = row + std::size_t(j);
      if (inspected[k]) next = j;
      const bool covered = j - previous[std::size_t(j)] <= dj || next - j <= dj;
      if (t.free[k]) {
        ++c.free_cells;
        c.covered_free_cells += covered;
      }
      if (t.traversable[k]) {
        ++c.traversable_cells;
        c.covered_traversable_cells += covered;
      }
    }
  }
  return c;
}

Plan plan(const GridAssets& assets, const PlannerSettings& settings) {
  const auto t_start = Clock::now();
  const GridGeometry& g = assets.geometry;
  Plan p;
  p.order = settings.order;
  p.sensor_width = settings.sensor_width;
  // --delta-j is the paper's parameter: giving it chooses the paper's spacing.
  p.spacing = settings.delta_j ? PlanSpacing::paper : settings.spacing;
  p.overlap = settings.overlap;
  p.clearance = settings.clearance;
  p.delta_j = resolveDeltaJ(settings, g);
  const bool paper = p.spacing == PlanSpacing::paper;
  if (settings.start && !g.inside(settings.start->i, settings.start->j))
    throw InputError("--start " + cellText(*settings.start),
                     "outside the grid (i in 0.." + std::to_string(g.i_max - 1) + ", j in 0.." +
                         std::to_string(g.j_max - 1) + ")");

  auto t0 = Clock::now();
  if (paper) {
    p.grids = computeTraversability(assets, p.delta_j);
    p.lattice = paperLattice(g, p.delta_j);
  } else {
    detail::sensorGrids(assets, p);
  }
  p.timings.grids = msSince(t0);
  const std::string margin = paper ? "delta_j = " + std::to_string(p.delta_j) + " cells"
                                   : "--clearance " + number(p.clearance) + " m";
  if (p.grids.regions == 0)
    throw InputError("assets", "no free cell: every cell is non-traversable or within " + margin +
                                   " of an obstacle (try a smaller " +
                                   (paper ? std::string("--sensor-width") : std::string("--clearance")) + ")");
  if (settings.start && !p.grids.isFree(*settings.start)) {
    const CellIndex c = *settings.start;
    const LabelId l = assets.label[g.index(c)];
    throw InputError("--start " + cellText(c),
                     assets.labels.traversable(l)
                         ? "the cell is within " + margin + " of an obstacle, " +
                               (paper ? "where the sensor would overhang it" : "closer than the robot may go")
                         : "the cell is '" + assets.labels.name(l) + "', which is not traversable");
  }
  // Reachability by region: the start's region, or the largest one's first
  // segment in travel order.
  if (settings.start) {
    p.start = *settings.start;
    p.start_region = p.grids.regionAt(p.start);
  } else {
    p.start_region = p.grids.largestRegion();
  }

  t0 = Clock::now();
  std::optional<SensorFootprint> footprint;
  if (paper) {
    p.segments = sampleSegments(p.grids);
  } else {
    footprint.emplace(assets, p.sensor_width);
    const auto tb = Clock::now();
    detail::sensorSampling(assets, p, *footprint);
    p.timings.borders += msSince(tb);
  }
  p.timings.sampling = msSince(t0);

  t0 = Clock::now();
  p.areas = paper ? decomposeAreas(p.segments, p.grids) : decomposeAreas(p.segments, p.grids, p.lattice.previous);
  std::vector<int> order;
  std::vector<ConnectingSegment> known;  // connections the ordering planned already
  if (p.order == PlanOrder::areas) {
    order = p.areas.order();
    for (std::size_t k = 0; k < p.segments.size(); ++k) p.segments[k].reversed = p.areas.reversed[k] != 0;
  } else if (p.order == PlanOrder::optimized) {
    OptimizedOrder o = optimizeOrder(p.segments, p.areas, p.grids, p.start_region, settings.start, settings.optimizer);
    known = std::move(o.connections);
    order = o.sequence;  // the start's region only: the filter below keeps it whole
    for (std::size_t k = 0; k < p.segments.size(); ++k) p.segments[k].reversed = o.reversed[k] != 0;
    p.tour = o.stats;
  } else {
    order.resize(p.segments.size());
    for (std::size_t k = 0; k < order.size(); ++k) order[k] = int(k);
  }
  const auto regionOf = [&](int k) { return p.grids.regionAt(p.segments[std::size_t(k)].begin()); };
  for (int k : order)
    if (regionOf(k) == p.start_region) p.sequence.push_back(k);
  if (p.sequence.empty())  // every region holds a segment by the sampling rule
    throw std::logic_error("plan: the start's region has no inspection segment");
  if (!settings.start) p.start = p.segments[std::size_t(p.sequence.front())].begin();
  for (int k : p.sequence) p.route.push_back({false, k});
  if (!paper) {
    const auto tb = Clock::now();
    insertBorderPasses(assets, p.segments, p.areas.area_of, p.borders, p.route);
    p.timings.borders += msSince(tb);
    if (p.order == PlanOrder::optimized) {
      // The tour ordered the areas without the passes; the polish orders
      // the runs with them (route_polish.hpp). Its connections are reused.
      std::vector<ConnectingSegment> polished;
      const auto tp = Clock::now();
      p.polish = polishRoute(g, p.grids.free, p.start, p.segments, p.borders, p.route, polished, settings.polish, known);
      settleBorderPasses(p.segments, p.areas.area_of, p.borders, p.route);
      p.sequence.clear();
      for (const RunRef& r : p.route)
        if (!r.border) p.sequence.push_back(r.index);
      p.timings.polish = msSince(tp);
      known.insert(known.end(), std::make_move_iterator(polished.begin()), std::make_move_iterator(polished.end()));
    }
  }
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    if (regionOf(int(k)) != p.start_region) {
      p.unreachable.push_back(int(k));
      p.stats.unreachable_cells += std::size_t(p.segments[k].cells());
    }
  }
  p.stats.unreachable_segments = p.unreachable.size();
  p.timings.ordering = msSince(t0);
  if (settings.strict && !p.unreachable.empty()) {
    const InspectionSegment& s = p.segments[std::size_t(p.unreachable.front())];
    throw InputError("--strict", std::to_string(p.unreachable.size()) + " inspection segments (" +
                                     std::to_string(p.stats.unreachable_cells) +
                                     " cells) cannot be reached from the start cell " + cellText(p.start) +
                                     ", the first at column j = " + std::to_string(s.j) + ", rows " +
                                     std::to_string(s.i_first) + ".." + std::to_string(s.i_last));
  }

  t0 = Clock::now();
  connectAll(p, settings.threads, known);
  if (footprint && settings.seam_turns) {
    const auto ts = Clock::now();
    p.seam_turns = addSeamTurns(p.grids, *footprint, p.segments, p.borders, p.route, p.connections);
    p.timings.seam_turns = msSince(ts);
  }
  p.timings.connecting = msSince(t0);

  t0 = Clock::now();
  std::size_t count = p.start != p.connections.front().to ? 1 : 0;
  for (std::size_t n = 0; n < p.route.size(); ++n) {
    const RunRef r = p.route[n];
    count += p.connections[n].cells.size() +
             (r.border ? p.borders[std::size_t(r.index)].cells.size() : std::size_t(p.segments[std::size_t(r.index)].cells()));
  }
  p.waypoints.reserve(count);
  detail::adviseHugePages(p.waypoints.data(), count * sizeof(Waypoint));
  if (p.start != p.connections.front().to)
    p.waypoints.push_back(makeWaypoint(assets, p.start, WaypointKind::connect, p.route.front().index));
  for (std::size_t n = 0; n < p.route.size(); ++n) {
    const RunRef r = p.route[n];
    for (CellIndex c : p.connections[n].cells)
      p.waypoints.push_back(makeWaypoint(assets, c, WaypointKind::connect, r.index));
    if (r.border) {
      for (CellIndex c : p.borders[std::size_t(r.index)].cells)
        p.waypoints.push_back(makeWaypoint(assets, c, WaypointKind::border, r.index));
      continue;
    }
    const InspectionSegment& s = p.segments[std::size_t(r.index)];
    for (int m = 0; m < s.cells(); ++m) p.waypoints.push_back(makeWaypoint(assets, s.at(m), WaypointKind::inspect, r.index));
  }

  PlanStatistics& st = p.stats;
  st.areas = p.areas.areas.size();
  st.segments = p.segments.size();
  st.border_passes = p.borders.size();
  for (const Waypoint& w : p.waypoints) {
    if (w.kind == WaypointKind::inspect) ++st.inspection_cells;
    if (w.kind == WaypointKind::connect) ++st.connecting_cells;
    if (w.kind == WaypointKind::border) ++st.border_cells;
  }
  for (std::size_t n = 1; n < p.waypoints.size(); ++n) {
    const Waypoint &a = p.waypoints[n - 1], &b = p.waypoints[n];
    const double d = (b.position - a.position).norm();
    const bool same_run = a.kind == b.kind && a.segment == b.segment;
    if (same_run && a.kind == WaypointKind::inspect)
      st.inspection_length_m += d;
    else if (same_run && a.kind == WaypointKind::border)
      st.border_length_m += d;
    else
      st.connecting_length_m += d;
  }
  st.path_length_m = st.inspection_length_m + st.border_length_m + st.connecting_length_m;
  st.coverage = coverage(p.grids, p.waypoints);
  if (footprint) detail::sensorStatistics(assets, p, *footprint);
  p.timings.projection = msSince(t0);
  p.timings.total = msSince(t_start);
  return p;
}

}  // namespace climbcover
