#include "climbcover/export/plan_json.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/coverage/summary.hpp"
#include "climbcover/coverage/sweep.hpp"
#include "climbcover/export/expected_coverage.hpp"

#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(PlanJson, HoldsTheStatisticsInOrder) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const std::string text = io::planJsonText(a.geometry, p);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  const std::vector<std::string> expected = {"format", "version", "order", "delta_j", "sensor_width", "spacing", "start", "areas",
                                             "segments", "inspection_cells", "connecting_cells",
                                             "inspection_length_m", "connecting_length_m", "path_length_m",
                                             "coverage", "unreachable_cells", "unreachable_segments"};
  EXPECT_EQ(keys, expected);
  EXPECT_EQ(j["format"], "climbcover-plan");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["order"], "areas");
  EXPECT_EQ(j["delta_j"], 1);
  EXPECT_EQ(j["start"]["i"], 20);
  EXPECT_EQ(j["areas"], p.stats.areas);
  EXPECT_EQ(j["segments"], p.segments.size());
  EXPECT_EQ(j["inspection_cells"], p.stats.inspection_cells);
  EXPECT_EQ(j["connecting_cells"], p.stats.connecting_cells);
  EXPECT_EQ(j["inspection_length_m"].get<double>(), p.stats.inspection_length_m);  // exact round trip
  EXPECT_EQ(j["path_length_m"].get<double>(), p.stats.path_length_m);
  EXPECT_EQ(j["coverage"]["free_cells"], p.stats.coverage.free_cells);
  EXPECT_EQ(j["coverage"]["covered_traversable_cells"], p.stats.coverage.covered_traversable_cells);
  // The pocket is reported, segment by segment, with where it is.
  ASSERT_FALSE(p.unreachable.empty());
  ASSERT_EQ(j["unreachable_segments"].size(), p.unreachable.size());
  std::size_t cells = 0;
  for (std::size_t n = 0; n < p.unreachable.size(); ++n) {
    const auto& u = j["unreachable_segments"][n];
    const InspectionSegment& s = p.segments[std::size_t(p.unreachable[n])];
    EXPECT_EQ(u["segment"], p.unreachable[n]);
    EXPECT_EQ(u["j"], s.j);
    EXPECT_EQ(u["i_first"], s.i_first);
    EXPECT_EQ(u["i_last"], s.i_last);
    EXPECT_NEAR(u["axial_m"].get<double>(), a.geometry.axial(s.j), 1e-12);
    cells += u["cells"].get<std::size_t>();
  }
  EXPECT_EQ(j["unreachable_cells"], cells);
  EXPECT_FALSE(j.contains("timings_ms"));
  EXPECT_EQ(text.back(), '\n');
}

TEST(PlanJson, TimingsOnlyWhenAsked) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  io::PlanJsonOptions timed;
  timed.timings = true;
  const nlohmann::ordered_json j = io::planJson(a.geometry, p, timed);
  ASSERT_TRUE(j.contains("timings_ms"));
  std::vector<std::string> keys;
  for (auto it = j["timings_ms"].begin(); it != j["timings_ms"].end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"grids", "sampling", "ordering", "connecting", "projection", "borders", "polish",
                                            "seam_turns", "total"}));
  EXPECT_EQ(j["timings_ms"]["total"].get<double>(), p.timings.total);
  EXPECT_GE(p.timings.total, p.timings.connecting);
}

TEST(PlanJson, SensorSpacingWritesItsSettingsPassesAndExpectedCoverage) {
  const GridAssets a = exportAssets();
  const Plan p = plan(a, PlannerSettings{});  // the default: --spacing sensor
  io::PlanJsonOptions o;
  o.expected = io::expectedSkinCoverage(a, p.waypoints, p.sensor_width);
  const nlohmann::ordered_json j = io::planJson(a.geometry, p, o);
  EXPECT_EQ(j["spacing"], "sensor");
  EXPECT_EQ(j["overlap"].get<double>(), 0.05);
  EXPECT_EQ(j["clearance"].get<double>(), 0.3);
  EXPECT_EQ(j["border_passes"], p.borders.size());
  EXPECT_EQ(j["border_length_m"].get<double>(), p.stats.border_length_m);
  EXPECT_EQ(j["seam_turns"]["turns"], p.seam_turns.turns);
  EXPECT_EQ(j["seam_turns"]["left"], p.seam_turns.left);
  EXPECT_EQ(j["seam_turns"]["added_cost"].get<double>(), p.seam_turns.added_cost);
  const auto& e = j["expected_skin_coverage"];
  EXPECT_EQ(e["scanned_share"].get<double>(), o.expected->scanned_share);
  EXPECT_GT(e["scanned_share"].get<double>(), 0.8);  // the fixture holds an unreachable pocket
  EXPECT_LE(e["scanned_share"].get<double>(), 1.0);
  EXPECT_GE(e["mean_multiplicity"].get<double>(), 1.0);
  EXPECT_NEAR(e["scanned_area_m2"].get<double>(), e["skin_area_m2"].get<double>() * e["scanned_share"].get<double>(), 1e-6);
}

TEST(PlanJson, OptimizedOrderAddsTheTourAfterTheOtherKeys) {
  const GridAssets a = exportAssets();
  PlannerSettings s;
  s.delta_j = 1;
  s.start = CellIndex{20, 5};
  s.order = PlanOrder::optimized;
  const Plan p = plan(a, s);
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(io::planJsonText(a.geometry, p));
  EXPECT_EQ(j["order"], "optimized");
  EXPECT_EQ(std::prev(j.end()).key(), "tour");
  const auto& t = j["tour"];
  EXPECT_EQ(t["clusters"], p.tour.clusters);
  double sum = 0;
  for (const ConnectingSegment& c : p.connections) sum += c.cost;
  EXPECT_NEAR(t["connecting_cost"].get<double>(), sum, 1e-9 * (1 + sum));
  EXPECT_LE(t["lower_bound"].get<double>(), t["connecting_cost"].get<double>() + 1e-9);
  EXPECT_NEAR(t["gap"].get<double>(), sum / t["lower_bound"].get<double>() - 1.0, 1e-9);
}

// plan.json's expected coverage samples the skin every 0.1 m, sweeps turns in
// 4-degree steps and the line as 3 points (every `plan` pays for it); the
// oracle is the same model at `coverage`'s fine settings (0.02 m, 2 degrees,
// 5 points) on the same plan.
TEST(PlanJson, ExpectedCoverageAgreesWithTheFineSweep) {
  const GridAssets a = exportAssets();
  const Plan p = plan(a, PlannerSettings{});
  const io::ExpectedCoverage e = io::expectedSkinCoverage(a, p.waypoints, p.sensor_width);
  EXPECT_EQ(e.sample_spacing_m, 0.1);
  EXPECT_EQ(e.turn_step_deg, 4.0);
  skin::SkinSamplingSettings fine;
  fine.spacing = 0.02;
  fine.surface_points = false;
  const skin::SkinSamples skin = skin::skinFromGrid(a, fine);
  skin::SweepSettings sw;
  sw.sensor_width = p.sensor_width;
  sw.max_turn_rad = 2 * M_PI / 180;
  const skin::CoverageSummary ref =
      skin::summarize(skin, skin::countPasses(skin, skin::posesFromWaypoints(a, p.waypoints), sw).passes);
  ASSERT_GT(ref.skin_area_m2, 0);
  EXPECT_NEAR(e.skin_area_m2, ref.skin_area_m2, 1e-3 * ref.skin_area_m2);
  // Measured: share 0.0002 lower, passes 0.0023 fewer on this 143 m2
  // cylinder; a sensor 10 % narrower moves them by 0.0024 and 0.11.
  EXPECT_NEAR(e.scanned_share, ref.scanned_share, 0.001);
  EXPECT_NEAR(e.mean_multiplicity, ref.mean_passes_scanned, 0.01);
  EXPECT_LT(ref.scanned_share, 1.0);  // the unreachable pocket: the comparison is not of two full scans
}
