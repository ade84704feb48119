// The skin coverage a plan is expected to give (issue 13), from the
// coverage library's model (issue 12): the traversable skin of the grid
// sampled by area, the sensor line swept along the plan's waypoints (on
// while the robot drives an inspection segment or a border pass). Written
// into plan.json as "expected_skin_coverage".
#pragma once
#include <array>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/waypoint.hpp"

namespace climbcover::io {

struct ExpectedCoverage {
  double sample_spacing_m = 0.05;  // skin samples this far apart (coverage's --spacing)
  double skin_area_m2 = 0, scanned_area_m2 = 0, scanned_share = 0;
  double mean_multiplicity = 0;         // passes per scanned square metre
  std::array<double, 5> area_by_passes{};  // m^2 scanned 0, 1, 2, 3, >= 4 times
};

// From the plan's waypoints and sensor width (Plan::waypoints,
// Plan::sensor_width). Not from Plan itself: planner.hpp's coverage()
// function and the coverage namespace cannot meet in one translation unit.
ExpectedCoverage expectedSkinCoverage(const GridAssets& assets, const std::vector<Waypoint>& waypoints,
                                      double sensor_width, double sample_spacing_m = 0.05);

}  // namespace climbcover::io
