#include "climbcover/coverage/summary.hpp"

#include <algorithm>
#include <stdexcept>

namespace climbcover::coverage {

CoverageSummary summarize(const SkinSamples& skin, const std::vector<std::uint16_t>& passes) {
  if (passes.size() != skin.size()) throw std::invalid_argument("summarize: one pass count per sample expected");
  CoverageSummary s;
  s.samples = skin.size();
  double weighted = 0;
  for (std::size_t n = 0; n < skin.size(); ++n) {
    const double a = skin.samples[n].area;
    s.skin_area_m2 += a;
    s.area_by_passes[std::min<std::size_t>(passes[n], 4)] += a;
    weighted += a * passes[n];
    if (passes[n] > 0) {
      s.scanned_area_m2 += a;
      ++s.scanned_samples;
    }
  }
  if (s.skin_area_m2 > 0) {
    s.scanned_share = s.scanned_area_m2 / s.skin_area_m2;
    s.mean_passes = weighted / s.skin_area_m2;
  }
  if (s.scanned_area_m2 > 0) s.mean_passes_scanned = weighted / s.scanned_area_m2;
  return s;
}

}  // namespace climbcover::coverage
