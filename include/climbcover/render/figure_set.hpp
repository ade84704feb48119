// Which figures `climbcover render` makes from what it was given, by name,
// as PNG bytes in memory (the CLI writes them into an AtomicDir):
//   radius     radius map R (Fig. 3a)          grid_maps.hpp
//   labels     label map L (Fig. 3b)           grid_maps.hpp
//   areas      obstacles and areas (Fig. 5)    area_figure.hpp
//   normals    normal field N (Fig. 9)         normal_figure.hpp
//   normals3d  N as 3D arrows (Fig. 9)         view3d_figure.hpp (normalScene)
//   view3d     3D views with the path (Fig. 7) view3d_figure.hpp
//   plan       the plan (Fig. 6)               plan_figure.hpp   (plan folder)
//   plan-none  the --order none plan (Fig. 6)  plan_figure.hpp   (when that plan exists)
//   track      simulated track over the plan   plan_figure.hpp   (when track.csv exists)
// Each is written as <name>.png.
#pragma once
#include <string>
#include <vector>

#include "climbcover/core/cloud.hpp"
#include "climbcover/plan/planner.hpp"
#include "climbcover/render/track_csv.hpp"

namespace climbcover::render {

struct RenderInput {
  const GridAssets* assets = nullptr;     // required
  const LabelledCloud* cloud = nullptr;   // cloud.pcd; the grid's points otherwise
  const Plan* plan = nullptr;             // the plan folder's plan; null for an assets folder
  const Plan* areas_plan = nullptr;       // decomposition to show when there is no `plan`
  const Plan* plan_none = nullptr;        // the --order none plan beside it
  const Track* track = nullptr;           // track.csv of the plan folder
};

struct RenderedFile {
  std::string name;  // figure name; the file is name + ".png"
  std::string png;
  int width = 0, height = 0;
};

// Every figure name, in the order they are rendered.
const std::vector<std::string>& figureNames();
// The names `input` can make.
std::vector<std::string> availableFigures(const RenderInput& input);
// `only` empty: every available figure. Otherwise each name must be known
// and available (InputError naming --only and saying what is missing).
std::vector<RenderedFile> renderFigures(const RenderInput& input, const std::vector<std::string>& only = {});

}  // namespace climbcover::render
