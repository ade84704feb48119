#include "climbcover/export/expected_coverage.hpp"

#include "climbcover/coverage/skin_samples.hpp"
#include "climbcover/coverage/summary.hpp"
#include "climbcover/coverage/sweep.hpp"

namespace climbcover::io {

ExpectedCoverage expectedSkinCoverage(const GridAssets& assets, const std::vector<Waypoint>& waypoints,
                                      double sensor_width, double spacing) {
  coverage::SkinSamplingSettings ss;
  ss.spacing = spacing;
  const coverage::SkinSamples skin = coverage::skinFromGrid(assets, ss);
  coverage::SweepSettings sw;
  sw.sensor_width = sensor_width;
  const coverage::SweepResult r = coverage::countPasses(skin, coverage::posesFromWaypoints(assets, waypoints), sw);
  const coverage::CoverageSummary s = coverage::summarize(skin, r.passes);
  ExpectedCoverage e;
  e.sample_spacing_m = spacing;
  e.skin_area_m2 = s.skin_area_m2;
  e.scanned_area_m2 = s.scanned_area_m2;
  e.scanned_share = s.scanned_share;
  e.mean_multiplicity = s.mean_passes_scanned;
  e.area_by_passes = s.area_by_passes;
  return e;
}

}  // namespace climbcover::io
