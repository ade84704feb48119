#include "climbcover/plan/planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "climbcover/core/error.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

PlannerSettings withDeltaJ(int dj, PlanOrder order = PlanOrder::areas) {
  PlannerSettings s;
  s.spacing = PlanSpacing::paper;
  s.delta_j = dj;
  s.order = order;
  return s;
}

std::string messageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}

// Everything the issue promises of a plan, checked against the grids.
void expectValidPlan(const GridAssets& a, const Plan& p) {
  const GridGeometry& g = a.geometry;
  const Traversability& t = p.grids;
  ASSERT_FALSE(p.waypoints.empty());
  EXPECT_EQ(p.waypoints.front().cell, p.start);
  for (std::size_t n = 0; n < p.waypoints.size(); ++n) {
    const Waypoint& w = p.waypoints[n];
    ASSERT_TRUE(t.isFree(w.cell)) << "waypoint " << n << " on a non-free cell";
    EXPECT_NEAR((w.position - a.point(w.cell.i, w.cell.j)).norm(), 0, 1e-12);
    if (n == 0) continue;
    const CellIndex u = p.waypoints[n - 1].cell, v = w.cell;
    ASSERT_TRUE(u != v && std::abs(u.i - v.i) <= 1 && std::abs(u.j - v.j) <= 1)
        << "waypoints " << n - 1 << " and " << n << " are not distinct 8-neighbours";
    ASSERT_FALSE(g.crossesSeam(u.i, v.i));
  }
  // The inspection waypoints are the reachable segments, whole, in travel order.
  std::vector<Waypoint> inspect;
  for (const Waypoint& w : p.waypoints)
    if (w.kind == WaypointKind::inspect) inspect.push_back(w);
  std::size_t n = 0;
  for (int k : p.sequence) {
    const InspectionSegment& s = p.segments[std::size_t(k)];
    for (int m = 0; m < s.cells(); ++m, ++n) {
      ASSERT_LT(n, inspect.size());
      EXPECT_EQ(inspect[n].cell, s.at(m));
      EXPECT_EQ(inspect[n].segment, k);
    }
  }
  EXPECT_EQ(n, inspect.size());
  // Reachability: the sequence is exactly the segments of the start's region.
  std::vector<std::uint8_t> listed(p.segments.size(), 0);
  for (int k : p.sequence) listed[std::size_t(k)] |= 1;
  for (int k : p.unreachable) listed[std::size_t(k)] |= 2;
  for (std::size_t k = 0; k < p.segments.size(); ++k) {
    const bool mine = t.regionAt(p.segments[k].begin()) == p.start_region;
    EXPECT_EQ(listed[k], mine ? 1 : 2) << "segment " << k;
  }
  // The border waypoints are the border passes, whole, in travel order.
  std::vector<CellIndex> border;
  for (const Waypoint& w : p.waypoints)
    if (w.kind == WaypointKind::border) border.push_back(w.cell);
  std::size_t nb = 0;
  for (const RunRef& r : p.route) {
    if (!r.border) continue;
    for (CellIndex c : p.borders[std::size_t(r.index)].cells) {
      ASSERT_LT(nb, border.size());
      EXPECT_EQ(border[nb++], c);
    }
  }
  EXPECT_EQ(nb, border.size());
  EXPECT_EQ(p.stats.border_cells, border.size());
  if (p.spacing == PlanSpacing::paper) {
    EXPECT_TRUE(p.borders.empty());
  }
  // Coverage (the definition), by brute force: every free cell of
  // the start's region is covered.
  std::vector<std::uint8_t> inspected(g.cells(), 0);
  for (const Waypoint& w : p.waypoints)
    if (w.kind != WaypointKind::connect) inspected[g.index(w.cell)] = 1;
  std::size_t free_cells = 0, covered_free = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      if (!t.isFree(i, j)) continue;
      bool covered = false;
      for (int c = std::max(0, j - p.delta_j); c <= std::min(g.j_max - 1, j + p.delta_j); ++c)
        covered = covered || inspected[g.index(i, c)];
      ++free_cells;
      covered_free += covered;
      if (t.regionAt({i, j}) == p.start_region && p.spacing == PlanSpacing::paper) {
        EXPECT_TRUE(covered) << "free cell " << i << "," << j << " uncovered";
      }
    }
  // --spacing sensor: every free cell of the start's region has a scanning
  // waypoint within half the sensor's width on the skin (the footprints are
  // that wide), by brute force over the waypoints.
  if (p.spacing == PlanSpacing::sensor) {
    for (int i = 0; i < g.i_max; ++i)
      for (int j = 0; j < g.j_max; ++j) {
        if (!t.isFree(i, j) || t.regionAt({i, j}) != p.start_region) continue;
        // Scanning waypoints can only be this near within a window of
        // rows and columns; look there (every cell of it, around the ring).
        const double rho = a.radius[g.index(i, j)], half = 0.5 * p.sensor_width;
        const int rows = std::min(g.i_max / 2, int(std::ceil(half / (rho * g.dtheta)))), cols = int(std::ceil(half / g.dz));
        bool near = false;
        for (int di = -rows; di <= rows && !near; ++di)
          for (int dj = -cols; dj <= cols && !near; ++dj) {
            const int wi = g.wrapRow(i + di), wj = j + dj;
            if (wj < 0 || wj >= g.j_max || !inspected[g.index(wi, wj)]) continue;
            const double u = a.radius[g.index(wi, wj)] * g.dtheta * std::abs(di), v = g.dz * dj;
            near = u * u + v * v <= half * half + 1e-9;
          }
        EXPECT_TRUE(near) << "free cell " << i << "," << j << " farther than half the sensor from any scan";
      }
  }
  EXPECT_EQ(p.stats.coverage.free_cells, free_cells);
  EXPECT_EQ(p.stats.coverage.covered_free_cells, covered_free);
  // Statistics add up.
  EXPECT_EQ(p.stats.inspection_cells, inspect.size());
  EXPECT_EQ(p.stats.inspection_cells + p.stats.border_cells + p.stats.connecting_cells, p.waypoints.size());
  double length = 0;
  for (std::size_t k = 1; k < p.waypoints.size(); ++k)
    length += (p.waypoints[k].position - p.waypoints[k - 1].position).norm();
  EXPECT_NEAR(p.stats.path_length_m, length, 1e-9 * (1 + length));
  EXPECT_EQ(p.stats.segments, p.segments.size());
  EXPECT_EQ(p.stats.unreachable_segments, p.unreachable.size());
}

}  // namespace

TEST(PlanOrder, NamesRoundTrip) {
  for (PlanOrder o : {PlanOrder::areas, PlanOrder::none, PlanOrder::optimized}) EXPECT_EQ(parsePlanOrder(name(o)), o);
  EXPECT_FALSE(parsePlanOrder("sorted").has_value());
}

TEST(Planner, RandomGridsGiveFullCoverageOfTheReachableRegion) {
  int with_unreachable = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const GridAssets a = randomAssets(seed, 30 + int(seed * 7 % 50), 40 + int(seed * 17 % 80), 3 + int(seed % 9));
    for (PlanOrder order : {PlanOrder::areas, PlanOrder::none, PlanOrder::optimized}) {
      for (int dj : {1, 2, 4}) {
        SCOPED_TRACE("seed " + std::to_string(seed) + " order " + std::string(name(order)) + " delta_j " +
                     std::to_string(dj));
        Plan p;
        try {
          p = plan(a, withDeltaJ(dj, order));
        } catch (const InputError&) {
          continue;  // a random grid may have no free cell at this delta_j
        }
        expectValidPlan(a, p);
        with_unreachable += !p.unreachable.empty();
      }
    }
  }
  EXPECT_GT(with_unreachable, 0) << "the random grids should include unreachable pockets";
}

TEST(Planner, SensorSpacingGivesValidPlansOnRandomGrids) {
  int with_borders = 0;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    const GridAssets a = randomAssets(seed, 30 + int(seed * 7 % 50), 40 + int(seed * 17 % 80), 3 + int(seed % 9));
    for (PlanOrder order : {PlanOrder::areas, PlanOrder::none, PlanOrder::optimized}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " order " + std::string(name(order)));
      PlannerSettings s;
      s.order = order;
      Plan p;
      try {
        p = plan(a, s);
      } catch (const InputError&) {
        continue;  // no free cell at this clearance
      }
      expectValidPlan(a, p);
      with_borders += !p.borders.empty();
    }
  }
  EXPECT_GT(with_borders, 30);
}

TEST(PlanSpacing, NamesRoundTrip) {
  for (PlanSpacing s : {PlanSpacing::sensor, PlanSpacing::paper}) EXPECT_EQ(parsePlanSpacing(name(s)), s);
  EXPECT_FALSE(parsePlanSpacing("dense").has_value());
}

TEST(Planner, CylinderHasExactLengthsAndOneBoustrophedonArea) {
  const double radius = 2.0, dz = 0.24;
  const GridAssets a = cylinder(40, 12, radius, dz);
  PlannerSettings s;
  s.spacing = PlanSpacing::paper;
  s.order = PlanOrder::areas;  // Algorithm 1: the first segment ascending, then alternating
  s.sensor_width = 1.0;  // delta_j = floor(1.0 / 0.48) = 2
  const Plan p = plan(a, s);
  expectValidPlan(a, p);
  EXPECT_EQ(p.delta_j, 2);
  ASSERT_EQ(p.segments.size(), 6u);  // columns 0, 2, ..., 10, each a whole column
  EXPECT_EQ(p.stats.areas, 1u);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(p.segments[k].reversed, k % 2 == 1);
  // Each connection steps along the edge row: one cell between, 2 dz long.
  EXPECT_EQ(p.stats.connecting_cells, 5u);
  const double chord = 2 * radius * std::sin(a.geometry.dtheta / 2);
  EXPECT_NEAR(p.stats.inspection_length_m, 6 * 39 * chord, 1e-5);
  EXPECT_NEAR(p.stats.connecting_length_m, 5 * 2 * dz, 1e-5);
  EXPECT_EQ(p.stats.coverage.covered_free_cells, 480u);
  EXPECT_EQ(p.stats.coverage.covered_traversable_cells, 480u);
  EXPECT_TRUE(p.unreachable.empty());
}

TEST(Planner, OrderNoneReproducesTheSamplingOrder) {
  for (unsigned seed : {3u, 8u, 21u}) {
    const GridAssets a = randomAssets(seed, 50, 70, 5);
    const Plan p = plan(a, withDeltaJ(2, PlanOrder::none));
    expectValidPlan(a, p);
    std::vector<int> expected;
    for (std::size_t k = 0; k < p.segments.size(); ++k)
      if (p.grids.regionAt(p.segments[k].begin()) == p.start_region) expected.push_back(int(k));
    EXPECT_EQ(p.sequence, expected);
    for (const auto& s : p.segments) EXPECT_FALSE(s.reversed);
  }
}

TEST(Planner, AreasOrderAppliesAlgorithm1) {
  const GridAssets a = randomAssets(12, 60, 90, 6);
  const Plan p = plan(a, withDeltaJ(2));
  expectValidPlan(a, p);
  std::vector<int> expected;
  for (int k : p.areas.order())
    if (p.grids.regionAt(p.segments[std::size_t(k)].begin()) == p.start_region) expected.push_back(k);
  EXPECT_EQ(p.sequence, expected);
  for (std::size_t k = 0; k < p.segments.size(); ++k) EXPECT_EQ(p.segments[k].reversed, p.areas.reversed[k] != 0);
}

TEST(Planner, UnreachablePocketsAreReportedNotDropped) {
  // A closed ring of hatch around a free pocket.
  GridAssets a = cylinder(60, 40);
  paintRect(a, 20, 10, 1, 20, label::kHatch);
  paintRect(a, 39, 10, 1, 20, label::kHatch);
  paintRect(a, 20, 10, 20, 1, label::kHatch);
  paintRect(a, 20, 29, 20, 1, label::kHatch);
  const Plan p = plan(a, withDeltaJ(1));
  expectValidPlan(a, p);
  ASSERT_FALSE(p.unreachable.empty());
  std::size_t pocket_cells = 0;
  for (int k : p.unreachable) {
    const InspectionSegment& s = p.segments[std::size_t(k)];
    EXPECT_TRUE(s.j > 10 && s.j < 29 && s.i_first > 20 && s.i_last < 39);
    pocket_cells += std::size_t(s.cells());
  }
  EXPECT_EQ(p.stats.unreachable_cells, pocket_cells);
  EXPECT_EQ(pocket_cells, 16u * 16u);  // rows 22..37, columns 12..27 stay free
  EXPECT_LT(p.stats.coverage.covered_free_cells, p.stats.coverage.free_cells);

  // --strict turns them into an error; --start inside the pocket plans it.
  PlannerSettings strict = withDeltaJ(1);
  strict.strict = true;
  EXPECT_NE(messageOf([&] { plan(a, strict); }).find("--strict"), std::string::npos);
  PlannerSettings inside = withDeltaJ(1);
  inside.start = CellIndex{30, 20};
  const Plan q = plan(a, inside);
  expectValidPlan(a, q);
  EXPECT_EQ(q.stats.inspection_cells, pocket_cells);
  EXPECT_EQ(q.unreachable.size(), p.sequence.size());
}

TEST(Planner, StartCellBeginsThePath) {
  const GridAssets a = cylinder(40, 20);
  PlannerSettings s = withDeltaJ(2);
  s.start = CellIndex{20, 9};
  const Plan p = plan(a, s);
  expectValidPlan(a, p);
  EXPECT_EQ(p.waypoints.front().kind, WaypointKind::connect);
  EXPECT_EQ(p.waypoints.front().segment, p.sequence.front());
  EXPECT_EQ(p.connections.front().from, (CellIndex{20, 9}));
  EXPECT_EQ(p.connections.front().from_segment, -1);
}

TEST(Planner, StartCellBeginsTheOptimizedPath) {
  const GridAssets a = randomAssets(5, 60, 90, 6);
  PlannerSettings s = withDeltaJ(2, PlanOrder::optimized);
  const Plan free_start = plan(a, s);
  s.start = free_start.waypoints[free_start.waypoints.size() / 2].cell;
  const Plan p = plan(a, s);
  expectValidPlan(a, p);
  EXPECT_EQ(p.connections.front().from, *s.start);
  EXPECT_EQ(p.connections.front().from_segment, -1);
}

TEST(Planner, IdenticalInputsGiveIdenticalPlans) {
  const GridAssets a = randomAssets(77, 70, 110, 8);
  const Plan p = plan(a, withDeltaJ(2, PlanOrder::optimized)), q = plan(a, withDeltaJ(2, PlanOrder::optimized));
  ASSERT_EQ(p.waypoints.size(), q.waypoints.size());
  for (std::size_t n = 0; n < p.waypoints.size(); ++n) {
    EXPECT_EQ(p.waypoints[n].cell, q.waypoints[n].cell);
    EXPECT_EQ(p.waypoints[n].kind, q.waypoints[n].kind);
    EXPECT_EQ(p.waypoints[n].segment, q.waypoints[n].segment);
    EXPECT_EQ(p.waypoints[n].position, q.waypoints[n].position);
  }
  EXPECT_EQ(p.stats.path_length_m, q.stats.path_length_m);
}

TEST(Planner, ThreadsDoNotChangeThePlan) {
  // The connections are planned by up to N threads taking them in any order;
  // each search must give the same cells and cost as the single-threaded run.
  for (unsigned seed : {3u, 19u}) {
    const GridAssets a = randomAssets(seed, 90, 160, 12);
    for (PlanOrder order : {PlanOrder::areas, PlanOrder::none, PlanOrder::optimized}) {
      PlannerSettings one = withDeltaJ(1);
      one.order = order;
      one.threads = 1;
      const Plan p = plan(a, one);
      ASSERT_GT(p.connections.size(), 10u);
      for (unsigned threads : {2u, 3u, 8u}) {
        PlannerSettings many = one;
        many.threads = threads;
        const Plan q = plan(a, many);
        ASSERT_EQ(p.connections.size(), q.connections.size());
        for (std::size_t n = 0; n < p.connections.size(); ++n) {
          EXPECT_EQ(p.connections[n].from, q.connections[n].from);
          EXPECT_EQ(p.connections[n].to, q.connections[n].to);
          EXPECT_EQ(p.connections[n].cost, q.connections[n].cost);
          EXPECT_EQ(p.connections[n].cells.size(), q.connections[n].cells.size());
        }
        ASSERT_EQ(p.waypoints.size(), q.waypoints.size());
        for (std::size_t n = 0; n < p.waypoints.size(); ++n) ASSERT_EQ(p.waypoints[n].cell, q.waypoints[n].cell) << n;
        EXPECT_EQ(p.stats.path_length_m, q.stats.path_length_m);
      }
    }
  }
}

TEST(Planner, SortingByAreasShortensThePath) {
  // A fuselage-like layout: hatches and window strips on both sides, wing
  // roots low on the sides (one across the seam), as in the paper's Figure 7.
  GridAssets a = cylinder(100, 226);
  paintRect(a, 20, 60, 8, 30, label::kWing);    // wing root, theta near -pi/2 .. 0
  paintRect(a, 96, 60, 8, 30, label::kWing);    // the other, across the seam
  paintRect(a, 40, 20, 12, 4, label::kHatch);   // doors
  paintRect(a, 40, 150, 12, 4, label::kHatch);
  paintRect(a, 60, 10, 3, 200, label::kWindow);  // traversable: no effect on B
  paintRect(a, 70, 120, 6, 6, label::kHatch);
  const Plan areas = plan(a, withDeltaJ(1, PlanOrder::areas));
  const Plan none = plan(a, withDeltaJ(1, PlanOrder::none));
  expectValidPlan(a, areas);
  expectValidPlan(a, none);
  EXPECT_EQ(areas.stats.inspection_cells, none.stats.inspection_cells);
  EXPECT_LE(areas.stats.path_length_m, 0.6 * none.stats.path_length_m);
  EXPECT_LE(double(areas.stats.connecting_cells), 0.2 * double(none.stats.connecting_cells));
}

TEST(PlannerSettings, ValidationNamesTheOption) {
  const GridAssets a = cylinder(40, 30);  // dz = 0.24
  PlannerSettings s;
  s.spacing = PlanSpacing::paper;
  s.sensor_width = 0.4;  // floor(0.4 / 0.48) = 0
  EXPECT_NE(messageOf([&] { plan(a, s); }).find("--sensor-width"), std::string::npos);
  s.sensor_width = -1;
  EXPECT_NE(messageOf([&] { plan(a, s); }).find("--sensor-width"), std::string::npos);
  s.sensor_width = 0.8;
  EXPECT_EQ(resolveDeltaJ(s, a.geometry), 1);
  s.sensor_width = 100;  // wider than 30 columns
  EXPECT_NE(messageOf([&] { plan(a, s); }).find("wider than the grid"), std::string::npos);
  s.delta_j = 0;
  EXPECT_NE(messageOf([&] { plan(a, s); }).find("--delta-j"), std::string::npos);
  s.delta_j = 3;  // overrides the sensor width
  EXPECT_EQ(resolveDeltaJ(s, a.geometry), 3);
  s.delta_j = 15;
  EXPECT_NE(messageOf([&] { plan(a, s); }).find("--delta-j"), std::string::npos);

  PlannerSettings start = withDeltaJ(2);
  start.start = CellIndex{40, 3};
  EXPECT_NE(messageOf([&] { plan(a, start); }).find("--start 40,3"), std::string::npos);
  GridAssets b = a;
  b.label[b.geometry.index(10, 10)] = label::kHatch;
  start.start = CellIndex{10, 10};
  EXPECT_NE(messageOf([&] { plan(b, start); }).find("hatch"), std::string::npos);
  start.start = CellIndex{11, 11};  // traversable but inside the dilation
  EXPECT_NE(messageOf([&] { plan(b, start); }).find("--start 11,11"), std::string::npos);

  GridAssets none = a;
  for (auto& l : none.label) l = label::kHatch;
  EXPECT_NE(messageOf([&] { plan(none, withDeltaJ(1)); }).find("no free cell"), std::string::npos);

  // --spacing sensor names its own options.
  PlannerSettings sensor;
  sensor.delta_j = 2;  // the paper's parameter: the paper's spacing
  EXPECT_EQ(plan(a, sensor).spacing, PlanSpacing::paper);
  sensor.delta_j.reset();
  sensor.overlap = 0.8;  // as wide as the sensor
  EXPECT_NE(messageOf([&] { plan(a, sensor); }).find("--overlap"), std::string::npos);
  sensor.overlap = -0.1;
  EXPECT_NE(messageOf([&] { plan(a, sensor); }).find("--overlap"), std::string::npos);
  sensor.overlap = 0.05;
  sensor.clearance = -1;
  EXPECT_NE(messageOf([&] { plan(a, sensor); }).find("--clearance"), std::string::npos);
  sensor.clearance = 0.3;
  sensor.start = CellIndex{10, 11};  // beside the hatch of b: 0.24 m along the axis
  EXPECT_NE(messageOf([&] { plan(b, sensor); }).find("--clearance"), std::string::npos);
  sensor.start = CellIndex{11, 10};  // 0.31 m across (a 2 m radius, 40 rows): free
  EXPECT_NO_THROW(plan(b, sensor));
  sensor.start.reset();
  EXPECT_NE(messageOf([&] { plan(none, sensor); }).find("--clearance"), std::string::npos);
}

TEST(Planner, OptimizedTourCostIsItsConnectionsCost) {
  // The tour's cost (the model the optimiser solved, its exact part) must be
  // what the weighted A* then draws, and no lower than its own bound.
  for (unsigned seed : {4u, 9u, 21u}) {
    const GridAssets a = randomAssets(seed, 80, 140, 10);
    for (bool with_start : {false, true}) {
      PlannerSettings s = withDeltaJ(2, PlanOrder::optimized);
      if (with_start) s.start = plan(a, s).waypoints.back().cell;
      const Plan p = plan(a, s);
      expectValidPlan(a, p);
      double sum = 0;
      // Most connections are the ordering's own A* paths, reused: each must
      // be exactly what a fresh search between its ends draws.
      ConnectionPlanner fresh(p.grids.geometry, p.grids.free);
      std::vector<CellIndex> cells;
      for (const ConnectingSegment& c : p.connections) {
        sum += c.cost;
        double cost = 0;
        ASSERT_TRUE(fresh.connect(c.from, c.to, cells, cost));
        EXPECT_EQ(cost, c.cost) << "seed " << seed;
        ASSERT_EQ(cells.size(), c.cells.size()) << "seed " << seed;
        for (std::size_t k = 0; k < cells.size(); ++k) EXPECT_EQ(cells[k], c.cells[k]);
      }
      EXPECT_NEAR(p.tour.cost, sum, 1e-9 * (1 + sum)) << "seed " << seed;
      EXPECT_LE(p.tour.lower_bound, p.tour.cost + 1e-9);
      EXPECT_GT(p.tour.lower_bound, 0.0);
      EXPECT_EQ(p.tour.clusters > 0, true);
    }
  }
}
