#include "render_cmd.hpp"

#include "coverage_cmd.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include "climbcover/cloud/cloud_plugin.hpp"
#include "climbcover/core/error.hpp"
#include "climbcover/export/plan_folder.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/io/imaging_plugin.hpp"
#include "climbcover/plan/planner.hpp"

namespace climbcover::cli {
namespace fs = std::filesystem;
namespace {

struct RenderOptions {
  std::string input, output, only, assets;
  double sensor_width = PlannerSettings{}.sensor_width;
  int delta_j = 0;
  bool sensor_given = false, delta_j_given = false;
};

std::vector<std::string> splitNames(const std::string& text) {
  std::vector<std::string> names;
  std::istringstream in(text);
  for (std::string n; std::getline(in, n, ',');) {
    while (!n.empty() && n.front() == ' ') n.erase(n.begin());
    while (!n.empty() && n.back() == ' ') n.pop_back();
    if (n.empty()) throw InputError("--only " + text, "empty figure name");
    names.push_back(n);
  }
  return names;
}

// "demo/plan/" and "demo/plan" name the same folder; "-none" is appended to the latter.
fs::path folder(const std::string& text) {
  fs::path p = fs::path(text).lexically_normal();
  if (p.filename().empty() && p.has_parent_path()) p = p.parent_path();
  return p;
}

// DIR is replaced as a whole: refuse one that holds the input or its assets
// (`render demo/plan -o demo` would delete the plan it draws).
void checkOutput(const fs::path& output, const std::vector<fs::path>& inputs) {
  std::error_code ec;
  const fs::path out = fs::weakly_canonical(output, ec);
  for (const fs::path& in : inputs) {
    const fs::path c = fs::weakly_canonical(in, ec);
    const auto mismatch = std::mismatch(out.begin(), out.end(), c.begin(), c.end());
    if (mismatch.first == out.end())
      throw InputError("-o " + output.string(), "would replace " + in.string() + ", which render reads; choose another folder");
  }
}

void run(const RenderOptions& o, const Output& out) {
  const fs::path input = folder(o.input);
  std::error_code ec;
  if (!fs::exists(input, ec)) throw InputError(input.string(), "does not exist");
  if (!fs::is_directory(input, ec))
    throw InputError(input.string(), "is not a folder (give an assets folder or a plan folder)");

  std::optional<io::PlanFolder> main_plan, none_plan;
  std::optional<io::AssetsFile> assets_file;
  std::optional<Plan> areas_plan;
  std::optional<render::Track> track;
  const GridAssets* assets = nullptr;
  fs::path assets_dir;
  if (io::isPlanFolder(input)) {
    if (o.sensor_given || o.delta_j_given)
      throw InputError(o.delta_j_given ? "--delta-j" : "--sensor-width",
                       "applies to an assets folder only (" + input.string() + " is a plan folder with its own)");
    main_plan = io::loadPlanFolder(input, o.assets.empty() ? fs::path() : fs::path(o.assets));
    assets = &main_plan->assets;
    assets_dir = main_plan->assets_dir;
    // demo (and a person following it) keeps the baseline beside the plan.
    const fs::path none = input.string() + "-none";
    if (main_plan->plan.order != PlanOrder::none && io::isPlanFolder(none)) {
      try {
        none_plan = io::loadPlanFolder(none, o.assets.empty() ? fs::path() : fs::path(o.assets));
        if (!(none_plan->assets.geometry == assets->geometry) || none_plan->assets.label != assets->label) {
          out.progress("render: " + none.string() + " was planned on other assets; no plan-none.png");
          none_plan.reset();
        }
      } catch (const InputError& e) {
        out.progress(std::string("render: no plan-none.png: ") + e.what());
      }
    }
    const fs::path track_file = input / "track.csv";
    if (fs::exists(track_file, ec)) track = render::parseTrackCsv(io::readFile(track_file), track_file.string());
  } else {
    if (!o.assets.empty()) throw InputError("--assets", "applies to a plan folder only (" + input.string() + " has no plan.json)");
    if (!fs::exists(input / "grid.json", ec))
      throw InputError(input.string(), "is neither a plan folder (no plan.json) nor an assets folder (no grid.json)");
    assets_file = io::readAssets(input);
    assets = &assets_file->grid;
    assets_dir = input;
    PlannerSettings s;
    s.sensor_width = o.sensor_width;
    if (o.delta_j_given) s.delta_j = o.delta_j;
    areas_plan = plan(*assets, s);
  }

  checkOutput(o.output, {input, assets_dir});
  io::AtomicDir::checkReplaceable(o.output, figuresFolderKind());
  std::optional<LabelledCloud> cloud;
  const fs::path cloud_file = assets_dir / "cloud.pcd";
  if (fs::exists(cloud_file, ec)) cloud = cloud::readLabelledCloud(cloud_file, assets->labels);

  render::RenderInput in;
  in.assets = assets;
  in.cloud = cloud ? &*cloud : nullptr;
  in.plan = main_plan ? &main_plan->plan : nullptr;
  in.areas_plan = areas_plan ? &*areas_plan : nullptr;
  in.plan_none = none_plan ? &none_plan->plan : nullptr;
  in.track = track ? &*track : nullptr;
  // coverage.png and coverage3d.png (issue 12) are measured again from a plan
  // folder holding coverage.json, with the settings it records.
  const std::vector<std::string> only = splitNames(o.only);
  std::vector<std::string> rest, coverage_names;
  for (const std::string& n : only) (n == "coverage" || n == "coverage3d" ? coverage_names : rest).push_back(n);
  std::vector<render::RenderedFile> files;
  if (only.empty() || !rest.empty()) files = io::imaging::plugin().renderFigures(in, rest);
  const fs::path coverage_file = input / skin::kCoverageJsonFile;
  const bool has_coverage = main_plan && fs::exists(coverage_file, ec);
  if (!coverage_names.empty() && !has_coverage)
    throw InputError("--only " + o.only, "coverage figures need a plan folder holding coverage.json (run `climbcover coverage` first)");
  if (has_coverage && (only.empty() || !coverage_names.empty())) {
    const CoverageOutcome c = measureCoverage(*main_plan, optionsFromCoverageJson(coverage_file), out);
    for (render::RenderedFile& fig : coverageFigures(*main_plan, c))
      if (only.empty() || std::find(coverage_names.begin(), coverage_names.end(), fig.name) != coverage_names.end())
        files.push_back(std::move(fig));
  }
  const std::vector<fs::path> written = writeFigures(o.output, files);
  for (std::size_t n = 0; n < files.size(); ++n)
    std::printf("%s (%d x %d)\n", written[n].string().c_str(), files[n].width, files[n].height);
}

}  // namespace

const io::FolderKind& figuresFolderKind() {
  static const io::FolderKind kind = [] {
    io::FolderKind k{"a folder of climbcover figures", {}};
    for (const std::string& n : render::figureNames()) k.files.push_back(n + ".png");
    for (const char* n : {"coverage.png", "coverage3d.png"}) k.files.push_back(n);  // coverage_cmd.cpp
    return k;
  }();
  return kind;
}

std::vector<fs::path> writeFigures(const fs::path& dir, const std::vector<render::RenderedFile>& files) {
  io::AtomicDir out(dir, figuresFolderKind());
  std::vector<fs::path> written;
  out.fill([&](const fs::path& tmp) {
    for (const render::RenderedFile& f : files) {
      io::writeFile(tmp / (f.name + ".png"), f.png);
      written.push_back(dir / (f.name + ".png"));
    }
  });
  out.commit();
  return written;
}

void addRender(CLI::App& app, Output& out) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "Draw the paper's figures (R, L, areas, plan, 3D views, normals, track) as PNGs from assets or a plan");
  sub->add_option("input", o->input, "Assets folder (from prepare) or plan folder (from plan)")->required();
  sub->add_option("-o,--output", o->output, "Folder for the PNGs (replaced as a whole)")->required();
  sub->add_option("--only", o->only,
                  "Comma-separated figures: radius,labels,areas,normals,normals3d,view3d,plan,plan-none,track (default: all "
                  "that the input allows)");
  sub->add_option("--assets", o->assets, "Plan folder only: the assets it was made from, if moved");
  auto* sw = sub->add_option("--sensor-width", o->sensor_width, "Assets folder only: sensor width for the areas figure (m)");
  auto* dj = sub->add_option("--delta-j", o->delta_j, "Assets folder only: delta_j for the areas figure (overrides)");
  sub->add_flag("-q,--quiet", out.quiet, "No progress on stderr");
  sub->callback([o, &out, sw, dj] {
    o->sensor_given = sw->count() > 0;
    o->delta_j_given = dj->count() > 0;
    run(*o, out);
  });
}

}  // namespace climbcover::cli
