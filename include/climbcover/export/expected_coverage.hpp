// The skin coverage a plan is expected to give (issue 13), from the
// coverage library's model (issue 12): the traversable skin of the grid
// sampled by area, the sensor line swept along the plan's waypoints (on
// while the robot drives an inspection segment or a border pass). Written
// into plan.json as "expected_skin_coverage".
//
// Coarser than `climbcover coverage` (samples every 0.03 m, turns in steps of
// 2 degrees, the sensor line as 5 points): every `plan` pays for this figure,
// and at 0.1 m, 4 degrees and 3 points it costs less than half of what 0.05 m,
// 2 degrees and 5 points did (0.44, same run, bench_write), while the scanned share stays within 0.02
// percentage points of the 0.02 m, 2-degree sweep on the example and the
// A330-MRTT (docs/performance.md, "Writes, third session"): a 4-degree step
// misses a sliver of 0.2 mm at the line's end, a 3-point line on the skin's
// curvature less than a millimetre. The real check is `climbcover coverage`.
#pragma once
#include <array>
#include <memory>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/waypoint.hpp"

namespace climbcover::skin {
struct SkinSamples;
}

namespace climbcover::io {

struct ExpectedCoverage {
  static constexpr double kSampleSpacing = 0.1;  // m
  static constexpr double kTurnStepDeg = 4;  // turns in place swept in steps this large
  static constexpr int kPointsPerHalf = 1;    // skin::SweepSettings::points_per_half: a 3-point line
  double sample_spacing_m = kSampleSpacing;  // skin samples this far apart (coverage's --spacing)
  double turn_step_deg = kTurnStepDeg;       // skin::SweepSettings::max_turn_rad, in degrees
  double skin_area_m2 = 0, scanned_area_m2 = 0, scanned_share = 0;
  double mean_multiplicity = 0;         // passes per scanned square metre
  std::array<double, 5> area_by_passes{};  // m^2 scanned 0, 1, 2, 3, >= 4 times
};

// From the plan's waypoints and sensor width (Plan::waypoints,
// Plan::sensor_width). Not from Plan itself: planner.hpp's coverage()
// function and the coverage namespace cannot meet in one translation unit.
ExpectedCoverage expectedSkinCoverage(const GridAssets& assets, const std::vector<Waypoint>& waypoints,
                                      double sensor_width, double sample_spacing_m = ExpectedCoverage::kSampleSpacing,
                                      double turn_step_deg = ExpectedCoverage::kTurnStepDeg,
                                      int points_per_half = ExpectedCoverage::kPointsPerHalf);

// The same in two steps. The skin samples depend on the assets alone, so
// `plan` takes them on a second thread while it plans, and `demo` once for
// all its plans; the sweep then runs on two threads (skin::SweepSettings::
// threads). The same figures as the call above, bit for bit.
std::shared_ptr<const skin::SkinSamples> expectedCoverageSkin(
    const GridAssets& assets, double sample_spacing_m = ExpectedCoverage::kSampleSpacing);
ExpectedCoverage expectedSkinCoverage(const skin::SkinSamples& skin, const GridAssets& assets,
                                      const std::vector<Waypoint>& waypoints, double sensor_width,
                                      double turn_step_deg = ExpectedCoverage::kTurnStepDeg,
                                      int points_per_half = ExpectedCoverage::kPointsPerHalf);

}  // namespace climbcover::io
