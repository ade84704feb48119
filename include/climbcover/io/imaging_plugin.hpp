// The imaging plugin, climbcover-imaging.so (io/plugin.hpp): everything that
// draws with OpenCV (the figures of render/, plan.png, the label legend).
// OpenCV's core and imgproc map 20 shared libraries in Debian's build (TBB,
// BLAS, LAPACK, gfortran, GLX, X11, ...): about 8 ms of every command's
// start-up when the binary linked them (docs/performance.md). The codecs
// (image_codec.hpp) and the planner need no OpenCV, so only commands that
// draw load it. The types cross as plain data; callers need only this
// header and the plain headers of the types they pass.
#pragma once
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace climbcover {
struct GridAssets;
struct Plan;
class LabelTable;
namespace skin {
struct SkinSamples;
struct CoverageReport;
}  // namespace skin
namespace render {
struct RenderInput;
struct RenderedFile;
}  // namespace render
}  // namespace climbcover

namespace climbcover::io::imaging {

inline constexpr const char* kPluginFile = "climbcover-imaging.so";
inline constexpr const char* kPluginEntry = "climbcover_imaging_plugin";

struct PluginTable {
  static constexpr std::uint32_t kAbi = 1;
  std::uint32_t abi;
  // io::encodeLegendPng (label_image.hpp).
  std::string (*legendPng)(const LabelTable& labels);
  // planPng (export/plan_png.hpp).
  std::string (*planPng)(const GridAssets& assets, const Plan& plan);
  // render::availableFigures, renderFigures (render/figure_set.hpp).
  std::vector<std::string> (*availableFigures)(const render::RenderInput& input);
  std::vector<render::RenderedFile> (*renderFigures)(const render::RenderInput& input,
                                                     const std::vector<std::string>& only);
  // render::coverageFigureFiles (render/coverage_figure.hpp): coverage.png, coverage3d.png.
  std::vector<render::RenderedFile> (*coverageFigures)(const GridAssets& assets, const skin::SkinSamples& skin,
                                                       const std::vector<std::uint16_t>& passes,
                                                       const skin::CoverageReport& report);
};

// Loads the plugin on first use; io::PluginError when it is missing.
const PluginTable& plugin();

// Loads the plugin on another thread, so that a command that will draw
// (plan writes plan.png) overlaps the loading with its reading and
// computing. Joins on destruction; a failure is left for plugin() to report.
class Preload {
 public:
  Preload();
  ~Preload();
  Preload(const Preload&) = delete;
  Preload& operator=(const Preload&) = delete;

 private:
  std::thread thread_;
};

}  // namespace climbcover::io::imaging
