// Seam turns (seam_turn.hpp), checked against the coverage library's sweep
// of the sensor line over the skin: the planner's model must find the strips
// beside the seam that the turns leave unscanned, and its half turns must
// scan them.
#include "climbcover/plan/seam_turn.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "climbcover/core/error.hpp"
#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/coverage/sweep.hpp"
#include "climbcover/plan/planner.hpp"
#include "climbcover/plan/sensor_footprint.hpp"
#include "climbcover/plan/waypoint.hpp"
#include "test_grids.hpp"

namespace climbcover {
namespace {

using testing::cylinder;

constexpr double kSensor = 0.8;

struct HandPlan {
  std::vector<InspectionSegment> segments;
  std::vector<BorderPass> passes;
  std::vector<RunRef> route;
  std::vector<ConnectingSegment> connections;
};

// Full-circle segments on `columns`, travelled in that order, each entered
// at the end nearer the last one's end; A* connections between them.
HandPlan comeBack(const Traversability& t, const std::vector<int>& columns) {
  HandPlan h;
  ConnectionPlanner astar(t.geometry, t.free);
  CellIndex here{0, columns.front()};
  for (std::size_t n = 0; n < columns.size(); ++n) {
    InspectionSegment s;
    s.j = columns[n];
    s.i_first = 0;
    s.i_last = t.geometry.i_max - 1;
    s.reversed = here.i != 0;
    h.segments.push_back(s);
    h.route.push_back({false, int(n)});
    ConnectingSegment c;
    c.from = here;
    c.to = s.begin();
    c.from_segment = int(n) - 1;
    c.to_segment = int(n);
    if (c.from != c.to) {
      EXPECT_TRUE(astar.connect(c.from, c.to, c.cells, c.cost));
    }
    h.connections.push_back(c);
    here = s.end();
  }
  return h;
}

std::vector<Waypoint> waypointsOf(const GridAssets& a, const HandPlan& h) {
  std::vector<Waypoint> w;
  if (h.connections.front().from != h.connections.front().to)
    w.push_back(makeWaypoint(a, h.connections.front().from, WaypointKind::connect, 0));
  for (std::size_t n = 0; n < h.route.size(); ++n) {
    for (CellIndex c : h.connections[n].cells) w.push_back(makeWaypoint(a, c, WaypointKind::connect, int(n)));
    const InspectionSegment& s = h.segments[n];
    for (int m = 0; m < s.cells(); ++m) w.push_back(makeWaypoint(a, s.at(m), WaypointKind::inspect, int(n)));
  }
  return w;
}

// Unscanned skin (m^2) in the strip of rows 0 and i_max - 1 between the
// first and last columns, by the coverage library's sweep (fine settings).
double unscannedBesideSeam(const GridAssets& a, const std::vector<Waypoint>& w, int j_lo, int j_hi) {
  skin::SkinSamplingSettings ss;
  ss.spacing = 0.02;
  const skin::SkinSamples skin = skin::skinFromGrid(a, ss);
  skin::SweepSettings sw;
  sw.sensor_width = kSensor;
  const skin::SweepResult r = skin::countPasses(skin, skin::posesFromWaypoints(a, w), sw);
  const GridGeometry& g = a.geometry;
  double unscanned = 0;
  for (int i : {0, g.i_max - 1})
    for (int j = j_lo; j <= j_hi; ++j) {
      const std::size_t k = g.index(i, j);
      for (std::uint32_t s = skin.cell_begin[k]; s < skin.cell_begin[k + 1]; ++s)
        if (r.passes[s] == 0) unscanned += skin.samples[s].area;
    }
  return unscanned;
}

void expectConnectionsValid(const Traversability& t, const HandPlan& before, const HandPlan& after) {
  ConnectionPlanner astar(t.geometry, t.free);
  std::vector<CellIndex> cells;
  for (std::size_t n = 0; n < after.connections.size(); ++n) {
    const ConnectingSegment &c = after.connections[n], &old = before.connections[n];
    EXPECT_EQ(c.from, old.from);
    EXPECT_EQ(c.to, old.to);
    // The cost is the path's own, step by step (eq. 4), and every step an
    // 8-neighbour off the seam.
    std::vector<CellIndex> path{c.from};
    path.insert(path.end(), c.cells.begin(), c.cells.end());
    if (c.from != c.to) path.push_back(c.to);
    double cost = 0;
    for (std::size_t m = 1; m < path.size(); ++m) {
      ASSERT_TRUE(std::abs(path[m].i - path[m - 1].i) <= 1 && std::abs(path[m].j - path[m - 1].j) <= 1 &&
                  path[m] != path[m - 1]);
      ASSERT_TRUE(t.isFree(path[m]));
      cost += astar.stepCost(path[m - 1], path[m]);
    }
    EXPECT_NEAR(c.cost, cost, 1e-9 * (1 + cost));
    if (c.back_out) {
      EXPECT_EQ(c.cells.front(), after.segments[n - 1].at(after.segments[n - 1].cells() - 2));
    }
    if (c.back_in) {
      EXPECT_EQ(c.cells.back(), after.segments[n].at(1));
    }
    if (!c.back_out && !c.back_in) {  // untouched: still exactly A*'s
      EXPECT_EQ(c.cells, old.cells);
      EXPECT_EQ(c.cost, old.cost);
    }
  }
}

TEST(SeamTurn, AnOrderThatComesBackLeavesAStripThatHalfTurnsScan) {
  // Columns 0.72 m apart (the sensor spacing of a 0.8 m line): 13 then 10
  // comes back, so 10's turns and 13's face the same side.
  const GridAssets a = cylinder(80, 40, 2.0);
  const Traversability t = computeTraversability(a, 1);
  const std::vector<int> columns{4, 7, 13, 10, 16, 19};
  HandPlan h = comeBack(t, columns);
  const SensorFootprint f(a, kSensor);
  const std::vector<SeamGap> gaps = seamGaps(t, f, h.segments, h.passes, h.route, h.connections);
  ASSERT_FALSE(gaps.empty());
  const double before = unscannedBesideSeam(a, waypointsOf(a, h), columns.front(), 19);
  // The sweep agrees that the strip is left: several tenths of a square metre.
  EXPECT_GT(before, 0.05);

  const HandPlan original = h;
  const SeamTurnReport r = addSeamTurns(t, f, h.segments, h.passes, h.route, h.connections);
  EXPECT_EQ(r.gaps, gaps.size());
  EXPECT_GE(r.turns, 1u);
  EXPECT_EQ(r.left, 0u);
  EXPECT_GT(r.added_cost, 0);
  EXPECT_TRUE(seamGaps(t, f, h.segments, h.passes, h.route, h.connections).empty());
  expectConnectionsValid(t, original, h);
  double added = 0;
  for (std::size_t n = 0; n < h.connections.size(); ++n) added += h.connections[n].cost - original.connections[n].cost;
  EXPECT_NEAR(added, r.added_cost, 1e-9);
  // What the sweep still misses is the sectors' rounding: under 1 % of it.
  const double after = unscannedBesideSeam(a, waypointsOf(a, h), columns.front(), 19);
  EXPECT_LT(after, 0.01 * before + 1e-3) << "before " << before;
}

TEST(SeamTurn, ABoustrophedonNeedsTurnsAtItsEndsOnly) {
  // Algorithm 1's order: each column is entered from one side and left to
  // the other, so its two turns face different sides and the strip between
  // columns is scanned. The path's first cell has no turn, nor its last, so
  // the stretches beside the first and the last column are left.
  const GridAssets a = cylinder(80, 40, 2.0);
  const Traversability t = computeTraversability(a, 1);
  HandPlan h = comeBack(t, {4, 7, 10, 13, 16});
  const SensorFootprint f(a, kSensor);
  const std::vector<SeamGap> gaps = seamGaps(t, f, h.segments, h.passes, h.route, h.connections);
  ASSERT_EQ(gaps.size(), 2u);
  EXPECT_EQ(gaps[0].column_low, 4);
  EXPECT_EQ(gaps[0].column_high, 7);
  EXPECT_EQ(gaps[1].column_low, 13);
  EXPECT_EQ(gaps[1].column_high, 16);
  EXPECT_LT(unscannedBesideSeam(a, waypointsOf(a, h), 7, 13), 1e-3);
  EXPECT_GT(unscannedBesideSeam(a, waypointsOf(a, h), 4, 7), 0.05);
  const HandPlan original = h;
  const SeamTurnReport r = addSeamTurns(t, f, h.segments, h.passes, h.route, h.connections);
  // One turn beside each end; a turn's new path may arrive at the next
  // column askew, and that column then needs one too.
  EXPECT_GE(r.turns, 2u);
  EXPECT_LE(r.turns, 4u);
  EXPECT_EQ(r.left, 0u);
  EXPECT_TRUE(seamGaps(t, f, h.segments, h.passes, h.route, h.connections).empty());
  expectConnectionsValid(t, original, h);
  EXPECT_LT(unscannedBesideSeam(a, waypointsOf(a, h), 4, 16), 1e-3);
}

TEST(SeamTurn, PlannerLeavesOnlyWhatNoEndCouldTurn) {
  // On random grids, sensor spacing: whatever the order, the plan's
  // connections leave no stretch the model can close, and turning them off
  // gives the same runs in the same order.
  int turned = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GridAssets a = testing::randomAssets(seed, 60 + int(seed * 7 % 40), 60 + int(seed * 13 % 60), 2 + int(seed % 5));
    for (PlanOrder order : {PlanOrder::areas, PlanOrder::optimized}) {
      PlannerSettings s;
      s.order = order;
      Plan on, off;
      try {
        on = plan(a, s);
        s.seam_turns = false;
        off = plan(a, s);
      } catch (const InputError&) {
        continue;
      }
      const SensorFootprint f(a, s.sensor_width);
      const std::vector<SeamGap> left = seamGaps(on.grids, f, on.segments, on.borders, on.route, on.connections);
      EXPECT_EQ(left.size(), on.seam_turns.left) << "seed " << seed;
      EXPECT_EQ(seamGaps(off.grids, f, off.segments, off.borders, off.route, off.connections).size(),
                on.seam_turns.gaps);
      ASSERT_EQ(on.route, off.route);
      turned += on.seam_turns.turns > 0;
    }
  }
  EXPECT_GT(turned, 0) << "the random grids should need some turns";
}

}  // namespace
}  // namespace climbcover
