// The tracking simulation: convergence, seam, and the metrics against
// hand-computed oracles.
#include "climbcover/track/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "climbcover/track/track_files.hpp"
#include "../support/error_of.hpp"
#include "export_fixture.hpp"
#include "track_test_util.hpp"

using namespace climbcover;
using namespace climbcover::testing;
using track::simulate;
using track::TrackSettings;

TEST(Simulation, StraightRowIsFollowedExactly) {
  const GridAssets a = cylinder(48, 40, 2.5);
  const GridGeometry& g = a.geometry;
  std::vector<CellIndex> cells;
  for (int i = 5; i <= 20; ++i) cells.push_back({i, 10});
  const Plan p = handPlan(a, cells, 0.6);
  const track::TrackResult r = simulate(a, p, {});
  ASSERT_TRUE(r.completed);
  EXPECT_LT(r.max_deviation_m, 1e-9);
  EXPECT_LT(r.mean_deviation_m, 1e-9);
  // 15 rows of 2.5 m * dtheta, driven at 0.1 m/s: time and distance to one step.
  const double length = 15 * 2.5 * g.dtheta;
  EXPECT_NEAR(r.distance_m, length, 0.1 * 0.05 + 1e-6);
  EXPECT_NEAR(r.time_s, length / 0.1, 0.05 + 1e-9);
  // The exact swept set: rows 5..20, columns 9..11 (0.24 m < 0.3 m < 0.48 m).
  std::size_t swept = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const bool expected = i >= 5 && i <= 20 && j >= 9 && j <= 11;
      EXPECT_EQ(bool(r.swept[g.index(i, j)]), expected) << i << "," << j;
      swept += expected;
    }
  EXPECT_EQ(r.swept_free_cells, swept);
  EXPECT_EQ(r.seam_crossings, 0u);
}

TEST(Simulation, StraightColumnAlongTheAxisIsFollowedExactly) {
  const GridAssets a = cylinder(48, 40, 2.5);
  std::vector<CellIndex> cells;
  for (int j = 30; j >= 4; --j) cells.push_back({17, j});  // -z
  const track::TrackResult r = simulate(a, handPlan(a, cells, 0.8), {});
  ASSERT_TRUE(r.completed);
  EXPECT_LT(r.max_deviation_m, 1e-9);
  EXPECT_NEAR(r.distance_m, 26 * 0.24, 0.006);
}

TEST(Simulation, CornersConvergeWithinAStep) {
  const GridAssets a = cylinder(48, 40, 2.5);
  // A square with diagonal corners cut: +theta, +z, diagonal, -theta, -z.
  const std::vector<CellIndex> cells = {{5, 5}, {6, 5}, {7, 5}, {8, 5}, {8, 6}, {8, 7}, {9, 8},
                                        {10, 9}, {9, 9}, {8, 9}, {7, 9}, {6, 9}, {6, 8}, {6, 7}};
  TrackSettings s;
  const track::TrackResult r = simulate(a, handPlan(a, cells, 0.8), s);
  ASSERT_TRUE(r.completed);
  // The robot stops at each corner and turns in place: it leaves the path
  // only by what one step overshoots plus the heading threshold's drift.
  EXPECT_LT(r.max_deviation_m, 0.01);
  EXPECT_EQ(r.samples.back().waypoint, int(cells.size()) - 1);
  // Time: the legs at 0.1 m/s plus a turn in place at each corner (the
  // heading error decays as exp(-K t) from at most pi to the threshold).
  const GridGeometry& g = a.geometry;
  double length = 0;
  for (std::size_t k = 1; k < cells.size(); ++k)
    length += std::hypot(2.5 * g.dtheta * (cells[k].i - cells[k - 1].i), 0.24 * (cells[k].j - cells[k - 1].j));
  const double turn = std::log(M_PI / s.controller.heading_threshold) / s.controller.gain;
  EXPECT_GT(r.time_s, length / 0.1);
  EXPECT_LT(r.time_s, length / 0.1 + 7 * (turn + 0.5));
  EXPECT_NEAR(r.distance_m, length, 0.02);
}

TEST(Simulation, NeverCrossesTheSeamEvenWhenThePathIsOnBothSides) {
  const GridAssets a = cylinder(48, 40, 2.5);
  // Up to the last row before the seam, along z, and back; then a leg from
  // row 0 to row 47 that a plan never has (it would cross the seam): the
  // controller takes the long way round, so the cable cannot wind.
  const std::vector<CellIndex> cells = {{45, 5}, {46, 5}, {47, 5}, {47, 6}, {46, 6}, {45, 6},
                                        {2, 8},  {1, 8},  {0, 8},  {47, 8}};
  const track::TrackResult r = simulate(a, handPlan(a, cells, 0.8), {});
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(r.seam_crossings, 0u);
  for (const auto& s : r.samples) {
    ASSERT_GE(s.state.theta, a.geometry.theta_min);
    ASSERT_LT(s.state.theta, a.geometry.theta_min + 2 * M_PI);
  }
  // The last leg alone is the whole way round but one row.
  EXPECT_GT(r.distance_m, 2.5 * (2 * M_PI - a.geometry.dtheta));
}

TEST(Simulation, RealPlanAcrossASeamWingMeetsTheDoneCriteria) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  TrackSettings s;
  s.sensor_width = 0.48;  // delta_j = 1 at dz 0.24: the plan's own line
  const track::TrackResult r = simulate(a, p, s);
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(r.seam_crossings, 0u);
  EXPECT_LT(r.max_deviation_m, s.sensor_width / 2);
  // Every cell the plan covers is swept; the pocket the plan cannot reach is not.
  EXPECT_GE(r.swept_free_cells, r.planned_free_cells);
  EXPECT_LE(r.swept_free_cells, r.free_cells);
  EXPECT_GE(r.swept_free_cells_always_on, r.swept_free_cells);
  ASSERT_FALSE(r.worst.empty());
  EXPECT_DOUBLE_EQ(r.worst.front().deviation, r.max_deviation_m);
  for (std::size_t k = 1; k < r.worst.size(); ++k) EXPECT_GE(r.worst[k - 1].deviation, r.worst[k].deviation);
}

TEST(Simulation, SameInputsGiveIdenticalFiles) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  TrackSettings s;
  s.every = 7;
  const track::TrackResult r1 = simulate(a, p, s), r2 = simulate(a, p, s);
  EXPECT_EQ(track::trackCsv(r1), track::trackCsv(r2));
  EXPECT_EQ(track::trackJson(r1, s), track::trackJson(r2, s));
  // Every 7th step and the last, and besides them only the steps where the
  // target changes or a turn in place ends.
  std::size_t regular = 0;
  for (const track::TrackSample& t : r1.samples) {
    const long step = std::lround(t.time / s.dt);
    regular += step % 7 == 0 || std::size_t(step) == r1.steps;
  }
  EXPECT_EQ(regular, r1.steps / 7 + 1 + (r1.steps % 7 != 0));
  EXPECT_LE(r1.samples.size(), regular + 2 * p.waypoints.size());
}

// Between two rows of track.csv the robot heads for one target, and a turn
// in place is written whole (issue 13: coverage --track scans the turns on
// a run's waypoints, and must see where they begin and end).
TEST(Simulation, WritesARowWhereTheTargetChangesAndWhereATurnEnds) {
  const GridAssets a = cylinder(48, 40, 2.5);
  const Plan p = handPlan(a, {{5, 5}, {6, 5}, {7, 5}, {7, 6}, {7, 7}}, 0.8);  // a right angle at (7, 5)
  TrackSettings s;
  s.every = 1'000'000;  // no regular rows but the first
  const track::TrackResult r = simulate(a, p, s);
  ASSERT_TRUE(r.completed);
  // Each target gets a row at the step it becomes the target.
  std::vector<int> firsts;
  for (std::size_t n = 0; n < r.samples.size(); ++n)
    if (n == 0 || r.samples[n].waypoint != r.samples[n - 1].waypoint) firsts.push_back(r.samples[n].waypoint);
  EXPECT_EQ(firsts, (std::vector<int>{1, 2, 3, 4}));
  // At (7, 5) the robot turns in place by about pi/2 with target 3: the row
  // where 3 becomes the target and the row where the turn ends share the
  // position, and the next row (the last) is away from it.
  bool turn = false;
  for (std::size_t n = 0; n + 2 < r.samples.size(); ++n) {
    const track::TrackSample &t0 = r.samples[n], &t1 = r.samples[n + 1];
    if (t0.waypoint != 3 || t1.waypoint != 3) continue;
    turn = turn || ((t1.pose.position - t0.pose.position).norm() < 1e-12 && std::abs(t1.state.psi - t0.state.psi) > 1.3);
  }
  EXPECT_TRUE(turn);
}

TEST(Simulation, ANonConvergingRunStopsAtTheStepLimit) {
  const GridAssets a = cylinder(48, 40, 2.5);
  const Plan p = handPlan(a, {{5, 5}, {6, 5}, {6, 6}, {5, 6}}, 0.8);
  TrackSettings s;
  s.max_steps = 10;
  const track::TrackResult r = simulate(a, p, s);
  EXPECT_FALSE(r.completed);
  EXPECT_EQ(r.steps, 10u);
  EXPECT_EQ(r.last_target, 1);
  // The automatic limit leaves room: the same path completes without it.
  const track::TrackResult full = simulate(a, p, {});
  EXPECT_TRUE(full.completed);
  EXPECT_LT(full.steps * 3, full.max_steps);
}

TEST(Simulation, RefusesBadSettingsNamingTheOption) {
  const GridAssets a = cylinder(48, 40, 2.5);
  const Plan p = handPlan(a, {{5, 5}, {6, 5}}, 0.8);
  TrackSettings s;
  s.dt = 0;
  EXPECT_NE(test::errorOf([&] { simulate(a, p, s); }).find("--dt"), std::string::npos);
  s = {};
  s.every = 0;
  EXPECT_NE(test::errorOf([&] { simulate(a, p, s); }).find("--every"), std::string::npos);
  s = {};
  s.controller.gain = 40;  // K dt = 2: the heading loop would diverge
  EXPECT_NE(test::errorOf([&] { simulate(a, p, s); }).find("--gain"), std::string::npos);
  s = {};
  s.sensor_width = -1;
  EXPECT_NE(test::errorOf([&] { simulate(a, p, s); }).find("--sensor-width"), std::string::npos);
  EXPECT_NE(test::errorOf([&] { simulate(a, handPlan(a, {}, 0.8), {}); }).find("no waypoints"), std::string::npos);
}

TEST(Simulation, SingleCellSegmentsAreSweptToo) {
  // Beside the seam the planner leaves one-cell segments, one per column,
  // joined along z (the demo's rows 0 at j = 86..90). No leg lies inside a
  // segment, yet each cell is an inspect waypoint the sensor must scan.
  const GridAssets a = cylinder(48, 40, 2.5);
  Plan p = handPlan(a, {{0, 5}, {0, 6}, {0, 7}, {0, 8}}, 0.3);  // half width 0.15 m < dz: only column j
  for (std::size_t k = 0; k < p.waypoints.size(); ++k) p.waypoints[k].segment = int(k);
  const track::TrackResult r = simulate(a, p, {});
  ASSERT_TRUE(r.completed);
  for (int j = 5; j <= 8; ++j) EXPECT_TRUE(r.swept[a.geometry.index(0, j)]) << j;
  EXPECT_FALSE(r.swept[a.geometry.index(0, 9)]);
  EXPECT_FALSE(r.swept[a.geometry.index(0, 4)]);
}
