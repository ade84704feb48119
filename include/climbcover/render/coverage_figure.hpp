// The skin coverage figures (issue 12): coverage.png, the scan multiplicity
// over the label map (every pixel the area-weighted passes of the skin
// samples in it, unscanned skin in red, obstacles in their label colours,
// paled), and coverage3d.png, the aircraft from three viewpoints with the
// unscanned skin in red.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "climbcover/coverage/coverage_json.hpp"
#include "climbcover/render/figure_set.hpp"
#include "climbcover/render/map_figure.hpp"

namespace climbcover::render {

inline const cv::Scalar kUnscannedBgr(0, 0, 230);

// `what` says which poses and sensor mode the passes come from (subtitle).
Figure coverageFigure(const GridAssets& assets, const skin::SkinSamples& skin,
                      const std::vector<std::uint16_t>& passes, const skin::CoverageReport& report);
Figure coverage3dFigure(const GridAssets& assets, const skin::SkinSamples& skin,
                        const std::vector<std::uint16_t>& passes, const skin::CoverageReport& report);

// Both as PNG files, "coverage" and "coverage3d" (what `coverage` writes;
// the binary calls it through the imaging plugin).
std::vector<RenderedFile> coverageFigureFiles(const GridAssets& assets, const skin::SkinSamples& skin,
                                              const std::vector<std::uint16_t>& passes,
                                              const skin::CoverageReport& report);

}  // namespace climbcover::render
