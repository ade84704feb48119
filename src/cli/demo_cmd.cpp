// `climbcover demo -o DIR`: the whole pipeline on the bundled example
// aircraft. prepare -> DIR/assets; the default plan (sensor-width spacing,
// border passes, optimized order) -> DIR/plan and the same in Algorithm 1's
// order -> DIR/plan-areas; the paper's spacing (--spacing paper) in the three
// orders: optimized -> DIR/plan-paper-optimized, sorted by areas (the
// paper's method) -> DIR/plan-paper, its baseline without sorting ->
// DIR/plan-none; with the comparison of the paper's Table 5, of the orders
// and of the two spacings; the figures of `render` -> DIR/render.
#include <cstdio>
#include <filesystem>
#include <future>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "climbcover/cloud/cloud_plugin.hpp"
#include "climbcover/core/error.hpp"
#include "climbcover/export/expected_coverage.hpp"
#include "climbcover/export/gltf_plugin.hpp"
#include "climbcover/export/scene_builder.hpp"
#include "climbcover/export/write_plan.hpp"
#include "climbcover/io/imaging_plugin.hpp"
#include "climbcover/plan/planner.hpp"
#include "climbcover/prepare/prepare.hpp"
#include "coverage_cmd.hpp"
#include "render_cmd.hpp"

namespace climbcover::cli {
namespace fs = std::filesystem;
namespace {

constexpr double kRobotSpeed = 0.1;  // m/s, the paper's robot (track's --speed default)

struct DemoOptions {
  std::string output = "demo", data;
};

// The bundled data: beside the executable's source tree (build/../data), or
// the source folder it was built from.
fs::path findData(const std::string& given) {
  if (!given.empty()) return given;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  for (const fs::path& candidate : {exe.parent_path().parent_path() / "data", fs::path(CLIMBCOVER_DATA_DIR)})
    if (fs::exists(candidate / "example" / "aircraft.obj", ec)) return candidate;
  throw InputError("--data", "cannot find the bundled example (data/example/aircraft.obj); pass --data DIR");
}

void runDemo(const DemoOptions& o, const Output& out) {
  const fs::path data = findData(o.data);
  const fs::path mesh = data / "example" / "aircraft.obj", rules = data / "example" / "rules.yaml";
  const fs::path dir = o.output;
  PrepareSettings ps;
  ps.rules = rules.string();
  out.progress("demo: prepare " + mesh.string() + " -> " + (dir / "assets").string());
  const PrepareResult prepared = prepare(mesh, ps, [&](const std::string& s) { out.progress("  " + s); });
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot create the folder: " + ec.message());
  // cloud.pcd lands with the grid assets, as `prepare` writes it: render's
  // 3D views draw the dense cloud from it.
  io::writeAssets(dir / "assets", prepared.assets,
                  [&](const fs::path& tmp) { cloud::writeLabelledCloud(tmp / "cloud.pcd", prepared.cloud); });

  struct Row {
    const char* name;
    PlanStatistics stats;
    io::ExpectedCoverage skin;
  };
  std::vector<Row> rows;
  std::vector<Plan> plans;  // kept for the figures
  // At the paper's spacing the three orders side by side: issue 14's
  // optimized one, then the paper's method (Table 5: sorting by areas and
  // without); then the default (sensor-width spacing, metric clearance,
  // border passes, optimized order) and the same in Algorithm 1's order.
  // demo/plan is the default.
  struct Variant {
    PlanSpacing spacing;
    PlanOrder order;
    const char* folder;
    const char* name;
  };
  // The expected coverage's skin samples, once for the five plans (taken beside the first).
  const std::shared_future<std::shared_ptr<const skin::SkinSamples>> expected_skin =
      std::async(std::launch::async, [&] { return io::expectedCoverageSkin(prepared.assets.grid); }).share();
  for (const Variant& v : {Variant{PlanSpacing::paper, PlanOrder::optimized, "plan-paper-optimized", "paper: optimized order"},
                           Variant{PlanSpacing::paper, PlanOrder::areas, "plan-paper", "paper: sorting by areas"},
                           Variant{PlanSpacing::paper, PlanOrder::none, "plan-none", "paper: without sorting"},
                           Variant{PlanSpacing::sensor, PlanOrder::optimized, "plan", "default: sensor, optimized"},
                           Variant{PlanSpacing::sensor, PlanOrder::areas, "plan-areas", "sensor, sorting by areas"}}) {
    PlannerSettings s;
    s.spacing = v.spacing;
    s.order = v.order;
    const fs::path target = dir / v.folder;
    out.progress("demo: plan --spacing " + std::string(name(v.spacing)) + " --order " + std::string(name(v.order)) +
                 " -> " + target.string());
    const Plan p = plan(prepared.assets.grid, s);
    io::PlanOutputOptions po;
    po.assets_dir = dir / "assets";
    po.skin = expected_skin;
    io::writePlan(target, prepared.assets.grid, p, po);
    rows.push_back({v.name, p.stats, io::expectedSkinCoverage(*expected_skin.get(), prepared.assets.grid, p.waypoints, p.sensor_width)});
    plans.push_back(p);
  }
  out.progress("demo: render -> " + (dir / "render").string());
  render::RenderInput figures;
  figures.assets = &prepared.assets.grid;
  figures.cloud = &prepared.cloud;
  figures.plan = &plans[3];
  figures.plan_none = &plans[2];
  // Skin coverage (issue 12) of the plan just written, on the example's mesh:
  // coverage.json into the plan folder, its figures with the others.
  const io::PlanFolder plan_folder = io::loadPlanFolder(dir / "plan");
  const CoverageOutcome skin = measureCoverage(plan_folder, CoverageOptions{}, out);
  std::vector<render::RenderedFile> rendered = climbcover::io::imaging::plugin().renderFigures(figures, {});
  for (render::RenderedFile& fig : coverageFigures(plan_folder, skin)) rendered.push_back(std::move(fig));
  {
    io::AtomicDir plan_out(dir / "plan", coverageFolderKind(), io::Existing::update);
    plan_out.fill([&](const fs::path& tmp) { io::writeFile(tmp / skin::kCoverageJsonFile, skin.json); });
    plan_out.commit();
  }
  {  // the 3D scene for any viewer, with the unscanned patches: what `export --gltf` writes from demo/plan
    io::SceneInputs in;
    in.unscanned = io::readUnscannedPatches(skin.json, (dir / "plan" / io::kCoverageJsonFile).string(),
                                            prepared.assets.grid.geometry);
    io::writeFileAtomic(dir / "plan" / io::kPlanGlbFile,
                        io::gltf_plugin::gltfBinary(io::buildScene(prepared.assets.grid, plans[3], in),
                                       std::string("climbcover ") + CLIMBCOVER_VERSION));
  }
  writeFigures(dir / "render", rendered);
  const GridGeometry& g = prepared.assets.grid.geometry;
  std::printf("example aircraft: %d x %d grid (%.1f deg x %.2f m), %zu areas, %zu inspection segments (paper spacing)\n",
              g.i_max, g.j_max, g.dtheta * 180 / M_PI, g.dz, rows[0].stats.areas, rows[0].stats.segments);
  std::printf("%-26s %9s %11s %10s %9s %10s %12s\n", "", "path (m)", "connect (m)", "connect wp", "time (h)",
              "skin scan", "multiplicity");
  for (const Row& r : rows)
    std::printf("%-26s %9.1f %11.1f %10zu %9.2f %9.2f%% %12.2f\n", r.name, r.stats.path_length_m,
                r.stats.connecting_length_m, r.stats.connecting_cells, r.stats.path_length_m / kRobotSpeed / 3600.0,
                100.0 * r.skin.scanned_share, r.skin.mean_multiplicity);
  std::printf("ratio areas/none (paper spacing): path %.2f, connecting waypoints %.2f (paper: 0.49 and 0.07)\n",
              rows[1].stats.path_length_m / rows[2].stats.path_length_m,
              double(rows[1].stats.connecting_cells) / double(std::max<std::size_t>(1, rows[2].stats.connecting_cells)));
  std::printf("ratio optimized/areas, connecting length: %.2f at the paper's spacing, %.2f at the sensor's\n",
              rows[0].stats.connecting_length_m / std::max(1e-9, rows[1].stats.connecting_length_m),
              rows[3].stats.connecting_length_m / std::max(1e-9, rows[4].stats.connecting_length_m));
  std::printf("ratio sensor/paper spacing (both sorted by areas): path %.2f; time at %.1f m/s, skin scanned by the sensor "
              "model of `coverage`\n",
              rows[4].stats.path_length_m / rows[1].stats.path_length_m, kRobotSpeed);
  const skin::CoverageSummary& on = skin.report.sensor_on.summary;
  std::printf("skin coverage of demo/plan, measured on the mesh: %.2f%% of %.1f m2 scanned, mean passes %.2f (sensor always on: %.2f%%, %.2f)\n",
              100 * on.scanned_share, on.skin_area_m2, on.mean_passes_scanned,
              100 * skin.report.always_on.summary.scanned_share, skin.report.always_on.summary.mean_passes_scanned);
  std::printf("outputs: %s/assets, %s/plan (plan.png, path.csv, poses.csv, path.ply, plan.json, plan.glb), %s/plan-areas, "
              "%s/plan-paper-optimized, %s/plan-paper, %s/plan-none, %s/render (figures)\n",
              dir.string().c_str(), dir.string().c_str(), dir.string().c_str(), dir.string().c_str(),
              dir.string().c_str(), dir.string().c_str(), dir.string().c_str());
}

}  // namespace

void addDemo(CLI::App& app, Output& out) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand("demo", "Prepare and plan the bundled example aircraft (optimized, areas and none: Table 5)");
  sub->add_option("-o,--output", o->output,
                  "Folder for assets/, plan/, plan-areas/, plan-paper-optimized/, plan-paper/, plan-none/ and render/")
      ->capture_default_str();
  sub->add_option("--data", o->data, "Folder holding example/aircraft.obj (default: the bundled data)");
  sub->add_flag("-q,--quiet", out.quiet, "No progress on stderr");
  sub->callback([o, &out] { runDemo(*o, out); });
}

}  // namespace climbcover::cli
