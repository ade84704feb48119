#include "climbcover/plan/route_polish.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "climbcover/core/error.hpp"
#include "climbcover/plan/planner.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// The connecting cost the planner draws for a route: an A* per junction.
double drawnCost(const GridGeometry& g, const std::vector<std::uint8_t>& free, CellIndex start,
                 const std::vector<InspectionSegment>& s, const std::vector<BorderPass>& b,
                 const std::vector<RunRef>& route) {
  ConnectionPlanner astar(g, free);
  std::vector<CellIndex> cells;
  double sum = 0, cost = 0;
  CellIndex here = start;
  for (const RunRef& r : route) {
    EXPECT_TRUE(astar.connect(here, runBegin(s, b, r), cells, cost));
    sum += cost;
    here = runEnd(s, b, r);
  }
  return sum;
}

}  // namespace

TEST(RoutePolish, UntanglesASweepIntoTheBoustrophedon) {
  // Four columns, all run upwards, the middle two swapped: the best route
  // from the first (which stays first and keeps its direction) is the
  // boustrophedon 0 up, 1 down, 2 up, 3 down.
  const GridGeometry g = makeGeometry(40, 16);
  const std::vector<std::uint8_t> free(g.cells(), 1);
  std::vector<InspectionSegment> s;
  for (int j : {2, 5, 8, 11}) s.push_back({j, 5, 30});
  std::vector<BorderPass> b;
  std::vector<RunRef> route = {{false, 0}, {false, 2}, {false, 1}, {false, 3}};
  const CellIndex start = s[0].begin();
  std::vector<InspectionSegment> serpentine = s;
  serpentine[1].reversed = serpentine[3].reversed = true;
  const double best = drawnCost(g, free, start, serpentine, b, {{false, 0}, {false, 1}, {false, 2}, {false, 3}});
  const double before = drawnCost(g, free, start, s, b, route);
  std::vector<ConnectingSegment> planned;
  const RoutePolishReport r = polishRoute(g, free, start, s, b, route, planned);
  EXPECT_NEAR(r.cost_before, before, 1e-9);
  EXPECT_NEAR(drawnCost(g, free, start, s, b, route), best, 1e-9);
  EXPECT_LT(best, before);
  EXPECT_EQ(route.front(), (RunRef{false, 0}));
  EXPECT_FALSE(s[0].reversed);
  // The connections it hands over are the A* paths of the route's junctions.
  ConnectionPlanner astar(g, free);
  for (const ConnectingSegment& c : planned) {
    std::vector<CellIndex> cells;
    double cost = 0;
    ASSERT_TRUE(astar.connect(c.from, c.to, cells, cost));
    EXPECT_EQ(cost, c.cost);
    EXPECT_EQ(cells, c.cells);
  }
}

TEST(RoutePolish, ItsCostBoundsTheDrawnOneAndEveryRunStays) {
  // On the planner's own routes (random obstacles, border passes): the route
  // is a permutation of the runs, the cost it computed is that of real
  // paths (so at least what A* then draws), and never above the cost before.
  int improved = 0;
  for (unsigned seed = 1; seed <= 24; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // Small grids and larger ones (more runs, longer stretches to reverse).
    const GridAssets a = seed <= 12 ? randomAssets(seed, 60, 90, 4 + int(seed % 5))
                                    : randomAssets(seed, 120, 200, 8 + int(seed % 9));
    PlannerSettings ps;
    ps.order = PlanOrder::optimized;
    ps.polish.max_rounds = 0;  // the route as the border passes left it
    Plan p;
    try {
      p = plan(a, ps);
    } catch (const InputError&) {
      continue;
    }
    std::vector<InspectionSegment> s = p.segments;
    std::vector<BorderPass> b = p.borders;
    std::vector<RunRef> route = p.route;
    std::vector<ConnectingSegment> planned;
    const double before = drawnCost(p.grids.geometry, p.grids.free, p.start, s, b, route);
    const RoutePolishReport r = polishRoute(p.grids.geometry, p.grids.free, p.start, s, b, route, planned);
    const double after = drawnCost(p.grids.geometry, p.grids.free, p.start, s, b, route);
    EXPECT_NEAR(r.cost_before, before, 1e-9 * (1 + before));
    EXPECT_LE(r.cost_after, r.cost_before + 1e-9);
    EXPECT_LE(after, r.cost_after + 1e-9 * (1 + after));
    improved += after < before - 1e-9;
    std::vector<RunRef> a0 = p.route, a1 = route;
    const auto less = [](RunRef x, RunRef y) { return std::tie(x.border, x.index) < std::tie(y.border, y.index); };
    std::sort(a0.begin(), a0.end(), less);
    std::sort(a1.begin(), a1.end(), less);
    EXPECT_EQ(a0, a1);
    // Each run keeps its cells (turned round or not).
    for (std::size_t k = 0; k < s.size(); ++k) {
      EXPECT_EQ(s[k].j, p.segments[k].j);
      EXPECT_EQ(s[k].i_first, p.segments[k].i_first);
      EXPECT_EQ(s[k].i_last, p.segments[k].i_last);
    }
    for (std::size_t k = 0; k < b.size(); ++k) {
      std::vector<CellIndex> x = b[k].cells, y = p.borders[k].cells;
      if (x != y) std::reverse(x.begin(), x.end());
      EXPECT_EQ(x, y);
    }
  }
  EXPECT_GT(improved, 3);
}

TEST(RoutePolish, ThePlannerScansTheSameCellsForLess) {
  // Whole plans with and without the polish: the same cells inspected and
  // passed along borders, never a costlier connection total.
  int improved = 0;
  for (unsigned seed = 20; seed <= 31; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const GridAssets a = randomAssets(seed, 60, 90, 4 + int(seed % 5));
    PlannerSettings ps;
    ps.order = PlanOrder::optimized;
    Plan polished, raw;
    try {
      polished = plan(a, ps);
      ps.polish.max_rounds = 0;
      raw = plan(a, ps);
    } catch (const InputError&) {
      continue;
    }
    const auto scanned = [](const Plan& p) {
      std::set<std::tuple<int, int>> cells;
      for (const Waypoint& w : p.waypoints)
        if (w.kind != WaypointKind::connect) cells.insert({w.cell.i, w.cell.j});
      return cells;
    };
    const auto cost = [](const Plan& p) {
      double c = 0;
      for (const ConnectingSegment& s : p.connections) c += s.cost;
      return c;
    };
    EXPECT_EQ(scanned(polished), scanned(raw));
    EXPECT_LE(cost(polished), cost(raw) + 1e-9);
    // The planner's sensor model sweeps each run's own cells; a border
    // pass's end cell that now meets the run beside it is dropped (the run
    // visits it), so the model may count a cell or two less or more.
    EXPECT_NEAR(double(polished.stats.model_scanned_cells), double(raw.stats.model_scanned_cells),
                1e-3 * double(raw.stats.model_traversable_cells));
    improved += cost(polished) < cost(raw) - 1e-9;
  }
  EXPECT_GT(improved, 3);
}
