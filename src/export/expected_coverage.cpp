#include "climbcover/export/expected_coverage.hpp"

#include <cmath>

#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/coverage/summary.hpp"
#include "climbcover/coverage/sweep.hpp"

namespace climbcover::io {

ExpectedCoverage expectedSkinCoverage(const GridAssets& assets, const std::vector<Waypoint>& waypoints,
                                      double sensor_width, double spacing, double turn_step_deg,
                                      int points_per_half) {
  skin::SkinSamplingSettings ss;
  ss.spacing = spacing;
  ss.surface_points = false;  // passes and areas only
  ss.parallel = false;        // writePlan runs this beside the other encoders
  const skin::SkinSamples skin = skin::skinFromGrid(assets, ss);
  skin::SweepSettings sw;
  sw.sensor_width = sensor_width;
  sw.max_turn_rad = turn_step_deg * M_PI / 180;
  sw.points_per_half = points_per_half;
  const skin::SweepResult r = skin::countPasses(skin, skin::posesFromWaypoints(assets, waypoints), sw);
  const skin::CoverageSummary s = skin::summarize(skin, r.passes);
  ExpectedCoverage e;
  e.sample_spacing_m = spacing;
  e.turn_step_deg = turn_step_deg;
  e.skin_area_m2 = s.skin_area_m2;
  e.scanned_area_m2 = s.scanned_area_m2;
  e.scanned_share = s.scanned_share;
  e.mean_multiplicity = s.mean_passes_scanned;
  e.area_by_passes = s.area_by_passes;
  return e;
}

}  // namespace climbcover::io
