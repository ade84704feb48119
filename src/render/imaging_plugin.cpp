// The entry point of climbcover-imaging.so (io/imaging_plugin.hpp): the
// drawing code of render/, plan.png and the label legend, with OpenCV.
// Built only into the plugin.
#include "climbcover/io/imaging_plugin.hpp"

#include <opencv2/core.hpp>

#include "../io/label_legend.hpp"
#include "climbcover/export/plan_png.hpp"
#include "climbcover/io/plugin.hpp"
#include "climbcover/render/coverage_figure.hpp"
#include "climbcover/render/figure_set.hpp"

namespace {
using climbcover::io::imaging::PluginTable;

// OpenCV's own threads (TBB) start on the first parallel call, which cost
// 4-50 ms in a fresh process against well under a millisecond for the work
// itself (docs/performance.md, "First call"). The figures are small, so
// OpenCV runs on the calling thread; set once, when the plugin is mapped.
const bool kSingleThreaded = (cv::setNumThreads(1), true);

std::vector<climbcover::render::RenderedFile> renderFigures(const climbcover::render::RenderInput& in,
                                                            const std::vector<std::string>& only) {
  return climbcover::render::renderFigures(in, only);
}

const PluginTable table{PluginTable::kAbi,
                        &climbcover::io::drawLegendPng,
                        &climbcover::io::planPng,
                        &climbcover::render::availableFigures,
                        &renderFigures,
                        &climbcover::render::coverageFigureFiles};
}  // namespace

CLIMBCOVER_PLUGIN_ENTRY(climbcover_imaging_plugin, table)
