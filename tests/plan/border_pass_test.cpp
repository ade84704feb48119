#include "climbcover/plan/border_pass.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "climbcover/plan/planner.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// A barrel with a hatch and a wing root across the seam, as on an airliner.
GridAssets hatchAndWing() {
  GridAssets a = cylinder(80, 90, 2.0, 0.24);
  paintRect(a, 20, 20, 10, 6, label::kHatch);
  paintRect(a, 75, 50, 12, 25, label::kWing);  // rows 75..79 and 0..6
  return a;
}

// Skin distance from the robot at cell c (its radius) to cell o, around the ring.
double skinDistance(const GridAssets& a, CellIndex c, CellIndex o) {
  const GridGeometry& g = a.geometry;
  const int rows = std::min(std::abs(c.i - o.i), g.i_max - std::abs(c.i - o.i));
  const double u = a.radius[g.index(c)] * g.dtheta * rows, v = g.dz * (c.j - o.j);
  return std::sqrt(u * u + v * v);
}

}  // namespace

TEST(BorderPass, ScanTheMarginTheSweepLeaves) {
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  ASSERT_FALSE(p.borders.empty());
  const GridGeometry& g = a.geometry;
  // The sweep alone (inspection waypoints) leaves margin cells farther than
  // half the sensor from any of them; with the border passes every
  // traversable cell has a scanning waypoint within half the sensor width.
  std::size_t missed_by_sweep = 0, missed = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      if (!p.grids.traversable[g.index(i, j)]) continue;
      double sweep = 1e9, any = 1e9;
      for (const Waypoint& w : p.waypoints) {
        if (w.kind == WaypointKind::connect) continue;
        const double d = skinDistance(a, w.cell, {i, j});
        any = std::min(any, d);
        if (w.kind == WaypointKind::inspect) sweep = std::min(sweep, d);
      }
      missed_by_sweep += sweep > 0.4;
      missed += any > 0.4;
    }
  EXPECT_GT(missed_by_sweep, 20u);
  EXPECT_EQ(missed, 0u);
  // The planner's own model agrees: all of the traversable skin is scanned.
  EXPECT_EQ(p.stats.model_scanned_cells, p.stats.model_traversable_cells);
  EXPECT_GT(p.stats.model_mean_multiplicity, 1.0);
  EXPECT_LT(p.stats.model_mean_multiplicity, 1.5);
}

TEST(BorderPass, FollowTheBorderAtTheClearance) {
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  const GridGeometry& g = a.geometry;
  std::size_t traced = 0;
  for (const BorderPass& b : p.borders) {
    ASSERT_FALSE(b.cells.empty());
    for (std::size_t n = 0; n < b.cells.size(); ++n) {
      const CellIndex c = b.cells[n];
      ASSERT_TRUE(p.grids.isFree(c));
      ASSERT_EQ(p.grids.regionAt(c), p.start_region);
      if (n > 0) {
        const CellIndex u = b.cells[n - 1];
        ASSERT_TRUE(u != c && std::abs(u.i - c.i) <= 1 && std::abs(u.j - c.j) <= 1);
        ASSERT_FALSE(g.crossesSeam(u.i, c.i));
      }
    }
    if (b.cells.size() <= 2) continue;  // reach passes: two cells beside a pocket
    ++traced;
    // Every cell of a traced pass lies on the free boundary: beside a cell
    // within the clearance of an obstacle, so at most one cell farther.
    for (CellIndex c : b.cells) {
      bool beside = false;
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj)
          if (g.inside(c.i + di, c.j + dj) && !p.grids.isFree(c.i + di, c.j + dj)) beside = true;
      EXPECT_TRUE(beside) << c.i << "," << c.j;
    }
  }
  EXPECT_GE(traced, 2u);  // around the hatch and along the wing root
}

TEST(BorderPass, AddLittleConnectingTravel) {
  // The passes go where they cost least: the connecting length grows by
  // less than the passes' own length would cost as separate trips.
  const GridAssets a = hatchAndWing();
  const Plan p = plan(a, PlannerSettings{});
  // Straight-line travel between the runs' ends, with and without the passes.
  double segments_only = 0;
  CellIndex here = p.start;
  for (const RunRef& r : p.route) {
    if (r.border) continue;
    const InspectionSegment& k = p.segments[std::size_t(r.index)];
    segments_only += (a.point(here.i, here.j) - a.point(k.begin().i, k.begin().j)).norm();
    here = k.end();
  }
  double with_passes = 0;
  here = p.start;
  for (const RunRef& r : p.route) {
    const CellIndex b = r.border ? p.borders[std::size_t(r.index)].begin() : p.segments[std::size_t(r.index)].begin();
    const CellIndex e = r.border ? p.borders[std::size_t(r.index)].end() : p.segments[std::size_t(r.index)].end();
    with_passes += (a.point(here.i, here.j) - a.point(b.i, b.j)).norm();
    here = e;
  }
  EXPECT_LT(with_passes - segments_only, 0.5 * p.stats.border_length_m + 1.0);
  for (const BorderPass& b : p.borders) EXPECT_GE(b.area, 0);
}

TEST(BorderPass, PaperSpacingHasNone) {
  PlannerSettings s;
  s.spacing = PlanSpacing::paper;
  const Plan p = plan(hatchAndWing(), s);
  EXPECT_TRUE(p.borders.empty());
  for (const Waypoint& w : p.waypoints) EXPECT_NE(w.kind, WaypointKind::border);
}

namespace {

// The cheapest insertion as first written (every pass against every
// position of the order, P x R), the oracle for the indexed one.
double ringless(const GridAssets& a, CellIndex p, CellIndex q) {  // the planner's metric: no wrap
  const GridGeometry& g = a.geometry;
  const double rp = a.radius[g.index(p)], rq = a.radius[g.index(q)];
  const double u = 0.5 * (rp + rq) * g.dtheta * (p.i - q.i), v = g.dz * (p.j - q.j);
  return std::sqrt(u * u + v * v);
}

void bruteForceInsertion(const GridAssets& a, const std::vector<InspectionSegment>& segments,
                         std::vector<BorderPass>& passes, std::vector<RunRef>& route) {
  const auto first = [&](const RunRef& r) {
    return r.border ? passes[std::size_t(r.index)].begin() : segments[std::size_t(r.index)].begin();
  };
  const auto last = [&](const RunRef& r) {
    return r.border ? passes[std::size_t(r.index)].end() : segments[std::size_t(r.index)].end();
  };
  for (std::size_t b = 0; b < passes.size(); ++b) {
    BorderPass& p = passes[b];
    double best = std::numeric_limits<double>::infinity();
    std::size_t best_at = route.size(), best_rotate = 0;
    bool best_reverse = false;
    const std::size_t len = p.cells.size();
    for (std::size_t n = 1; n <= route.size(); ++n) {
      const CellIndex x = last(route[n - 1]);
      const bool has_next = n < route.size();
      const CellIndex y = has_next ? first(route[n]) : x;
      const double base = has_next ? ringless(a, x, y) : 0;
      if (p.closed) {
        for (std::size_t r = 0; r < len; r += std::max<std::size_t>(1, len / 16)) {
          const double cost = ringless(a, x, p.cells[r]) + (has_next ? ringless(a, p.cells[(r + len - 1) % len], y) : 0) - base;
          if (cost < best) best = cost, best_at = n, best_rotate = r, best_reverse = false;
        }
        continue;
      }
      for (bool reverse : {false, true}) {
        const CellIndex in = reverse ? p.end() : p.begin(), out = reverse ? p.begin() : p.end();
        const double cost = ringless(a, x, in) + (has_next ? ringless(a, out, y) : 0) - base;
        if (cost < best) best = cost, best_at = n, best_reverse = reverse;
      }
    }
    if (p.closed) std::rotate(p.cells.begin(), p.cells.begin() + std::ptrdiff_t(best_rotate), p.cells.end());
    if (best_reverse) std::reverse(p.cells.begin(), p.cells.end());
    route.insert(route.begin() + std::ptrdiff_t(best_at), RunRef{true, int(b)});
  }
}

}  // namespace

// The indexed insertion (linear in the runs) chooses exactly what trying
// every pass at every position of the order chooses: on random orders with
// long jumps between areas, open passes and loops, and radii that differ
// per cell (so that no two insertions cost the same).
TEST(BorderPass, InsertionMatchesTryingEveryPosition) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed);
    GridAssets a = cylinder(60, 300, 2.0, 0.24);
    std::uniform_real_distribution<float> radius(1.0f, 2.5f);
    for (float& r : a.radius) r = radius(rng);
    const GridGeometry& g = a.geometry;
    // Each pass in a block of 5 columns of its own, the segments in the
    // other blocks: no pass begins or ends where another run does, so the
    // junction trimming keeps every cell; the passes lie across the
    // junctions between the segments around them.
    std::vector<int> blocks(60);
    for (int n = 0; n < 60; ++n) blocks[std::size_t(n)] = 5 * n;
    std::shuffle(blocks.begin(), blocks.end(), rng);
    std::vector<InspectionSegment> segments;
    std::vector<int> area_of;
    const int count = 20 + int(seed * 7);
    for (int k = 0; k < count; ++k) {
      InspectionSegment s;
      s.j = blocks[15 + rng() % 45] + int(rng() % 5);
      s.i_first = int(rng() % 40);
      s.i_last = s.i_first + int(rng() % 20);
      s.reversed = rng() % 2;
      segments.push_back(s);
      area_of.push_back(k / 5);
    }
    std::vector<RunRef> route;
    for (int k = 0; k < count; ++k) route.push_back({false, k});
    if (seed % 2)
      std::shuffle(route.begin() + 1, route.end(), rng);  // long jumps between runs
    else  // along the axis: short junctions, as in a sweep
      std::sort(route.begin(), route.end(), [&](const RunRef& x, const RunRef& y) {
        return segments[std::size_t(x.index)].j < segments[std::size_t(y.index)].j;
      });
    std::vector<BorderPass> passes;
    for (int b = 0; b < 15; ++b) {
      BorderPass p;
      CellIndex c{int(rng() % 52), blocks[std::size_t(b)] + int(rng() % 2)};
      if (b % 4 == 0) {  // a loop round a 3 x 3 block
        for (int di = 0; di < 4; ++di) p.cells.push_back({c.i + di, c.j});
        for (int dj = 1; dj < 4; ++dj) p.cells.push_back({c.i + 3, c.j + dj});
        for (int di = 2; di >= 0; --di) p.cells.push_back({c.i + di, c.j + 3});
        for (int dj = 2; dj >= 1; --dj) p.cells.push_back({c.i, c.j + dj});
        p.closed = true;
      } else {  // a walk along i, one column
        for (int n = 0, len = 1 + int(rng() % 8); n < len; ++n) p.cells.push_back({c.i + n, c.j});
      }
      for (const CellIndex& q : p.cells) ASSERT_TRUE(g.inside(q.i, q.j));
      passes.push_back(p);
    }
    std::vector<BorderPass> expected_passes = passes;
    std::vector<RunRef> expected_route = route;
    bruteForceInsertion(a, segments, expected_passes, expected_route);
    insertBorderPasses(a, segments, area_of, passes, route);
    // insertBorderPasses renumbers the passes in travel order.
    ASSERT_EQ(route.size(), expected_route.size()) << seed;
    int area = -1;
    for (std::size_t n = 0; n < route.size(); ++n) {
      ASSERT_EQ(route[n].border, expected_route[n].border) << seed << " at " << n;
      if (!route[n].border) {
        EXPECT_EQ(route[n].index, expected_route[n].index) << seed << " at " << n;
        area = area_of[std::size_t(route[n].index)];
        continue;
      }
      const BorderPass &got = passes[std::size_t(route[n].index)], &want = expected_passes[std::size_t(expected_route[n].index)];
      EXPECT_EQ(got.cells, want.cells) << seed << " at " << n;
      EXPECT_EQ(got.area, area) << seed << " at " << n;
    }
  }
}
