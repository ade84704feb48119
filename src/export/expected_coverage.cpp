#include "climbcover/export/expected_coverage.hpp"

#include <cmath>

#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/coverage/summary.hpp"
#include "climbcover/coverage/sweep.hpp"

namespace climbcover::io {

std::shared_ptr<const skin::SkinSamples> expectedCoverageSkin(const GridAssets& assets, double spacing) {
  skin::SkinSamplingSettings ss;
  ss.spacing = spacing;
  ss.surface_points = false;  // passes and areas only
  ss.parallel = false;        // beside the planner or the other encoders
  return std::make_shared<const skin::SkinSamples>(skin::skinFromGrid(assets, ss));
}

ExpectedCoverage expectedSkinCoverage(const skin::SkinSamples& skin, const GridAssets& assets,
                                      const std::vector<Waypoint>& waypoints, double sensor_width,
                                      double turn_step_deg, int points_per_half) {
  skin::SweepSettings sw;
  sw.sensor_width = sensor_width;
  sw.max_turn_rad = turn_step_deg * M_PI / 180;
  sw.points_per_half = points_per_half;
  sw.threads = 2;
  const skin::SweepResult r = skin::countPasses(skin, skin::posesFromWaypoints(assets, waypoints), sw);
  const skin::CoverageSummary s = skin::summarize(skin, r.passes);
  ExpectedCoverage e;
  e.sample_spacing_m = skin.spacing;
  e.turn_step_deg = turn_step_deg;
  e.skin_area_m2 = s.skin_area_m2;
  e.scanned_area_m2 = s.scanned_area_m2;
  e.scanned_share = s.scanned_share;
  e.mean_multiplicity = s.mean_passes_scanned;
  e.area_by_passes = s.area_by_passes;
  return e;
}

ExpectedCoverage expectedSkinCoverage(const GridAssets& assets, const std::vector<Waypoint>& waypoints,
                                      double sensor_width, double spacing, double turn_step_deg,
                                      int points_per_half) {
  return expectedSkinCoverage(*expectedCoverageSkin(assets, spacing), assets, waypoints, sensor_width, turn_step_deg,
                              points_per_half);
}

}  // namespace climbcover::io
