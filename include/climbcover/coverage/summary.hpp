// What the passes add up to (issue 12): the traversable skin area, the area
// scanned, and the area scanned exactly 1, 2, 3 and >= 4 times.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "climbcover/coverage/skin_samples.hpp"

namespace climbcover::coverage {

struct CoverageSummary {
  double skin_area_m2 = 0;     // the traversable skin
  double scanned_area_m2 = 0;  // under the sensor at least once
  double scanned_share = 0;    // scanned / skin, 0..1 (0 for no skin)
  // area_by_passes[k]: area scanned exactly k times, k = 0..3; [4]: 4 times or more.
  std::array<double, 5> area_by_passes{};
  double mean_passes = 0;          // area-weighted over the whole skin
  double mean_passes_scanned = 0;  // area-weighted over the scanned skin
  std::size_t samples = 0, scanned_samples = 0;
};

// `passes` has one entry per sample (SweepResult::passes).
CoverageSummary summarize(const SkinSamples& skin, const std::vector<std::uint16_t>& passes);

}  // namespace climbcover::coverage
