#include "climbcover/render/figure_set.hpp"

#include <algorithm>
#include <stdexcept>

#include "climbcover/core/error.hpp"
#include "climbcover/render/area_figure.hpp"
#include "climbcover/render/grid_maps.hpp"
#include "climbcover/render/normal_figure.hpp"
#include "climbcover/render/plan_figure.hpp"
#include "climbcover/render/png.hpp"
#include "climbcover/render/view3d_figure.hpp"

namespace climbcover::render {
namespace {

bool contains(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}

std::string needs(const std::string& name) {
  if (name == "plan") return "a plan folder";
  if (name == "plan-none") return "a plan folder with an --order none plan beside it (PLAN-none)";
  if (name == "track") return "a plan folder holding track.csv";
  return "a plan or areas";
}

Figure make(const std::string& name, const RenderInput& in) {
  const GridAssets& a = *in.assets;
  if (name == "radius") return radiusFigure(a);
  if (name == "labels") return labelFigure(a);
  if (name == "areas") return areaFigure(a, in.plan ? *in.plan : *in.areas_plan);
  if (name == "normals") return normalFigure(a);
  if (name == "plan") return planFigure(a, *in.plan, "plan --order " + std::string(climbcover::name(in.plan->order)));
  if (name == "plan-none") return planFigure(a, *in.plan_none, "plan --order none (the paper's baseline)");
  if (name == "track") return trackFigure(a, *in.plan, *in.track);
  if (name == "view3d") {
    Scene s = in.cloud ? sceneFromCloud(*in.cloud, a) : sceneFromGrid(a);
    std::string title = "labels";
    if (in.plan) {
      s.path = &in.plan->waypoints;
      title = "labels and the path (order " + std::string(climbcover::name(in.plan->order)) + ")";
      if (in.track) {
        for (const TrackSample& t : in.track->samples) s.track.push_back(t.position);
        title += " and the simulated track";
      }
    }
    return view3dFigure(s, a.labels, a.frame, "3D view (paper Fig. 7): " + title);
  }
  if (name == "normals3d") {
    const GridGeometry& g = a.geometry;
    // About 30 x 60 arrows, 2.5 cell spacings long: dense enough to see the
    // field turn at nose and tail, sparse enough to see the skin between.
    const Scene s = sceneFromGrid(a);
    return view3dFigure(normalScene(a, std::max(1, g.i_max / 30), std::max(1, g.j_max / 60), 2.5 * s.spacing),
                        a.labels, a.frame, "Normal field N in 3D (paper Fig. 9)");
  }
  throw std::logic_error("unknown figure " + name);
}

}  // namespace

std::vector<std::string> availableFigures(const RenderInput& in) {
  std::vector<std::string> out = {"radius", "labels"};
  if (in.plan || in.areas_plan) out.push_back("areas");
  out.push_back("normals");
  out.push_back("normals3d");
  out.push_back("view3d");
  if (in.plan) out.push_back("plan");
  if (in.plan_none) out.push_back("plan-none");
  if (in.plan && in.track) out.push_back("track");
  return out;
}

std::vector<RenderedFile> renderFigures(const RenderInput& in, const std::vector<std::string>& only) {
  if (!in.assets) throw std::invalid_argument("renderFigures: no assets");
  const std::vector<std::string> available = availableFigures(in);
  for (const std::string& n : only) {
    if (!contains(figureNames(), n)) {
      std::string all;
      for (const std::string& k : figureNames()) all += (all.empty() ? "" : ",") + k;
      throw InputError("--only", "unknown figure '" + n + "' (figures: " + all + ")");
    }
    if (!contains(available, n)) throw InputError("--only", "figure '" + n + "' needs " + needs(n));
  }
  std::vector<RenderedFile> out;
  for (const std::string& n : figureNames()) {
    if (!contains(available, n) || (!only.empty() && !contains(only, n))) continue;
    const Figure f = make(n, in);
    out.push_back({n, encodePng(f.image), f.image.cols, f.image.rows});
  }
  return out;
}

}  // namespace climbcover::render
