// `climbcover demo -o DIR`: the whole pipeline on the bundled example
// aircraft. prepare -> DIR/assets, plan (Algorithm 1) -> DIR/plan, and the
// paper's baseline without sorting by areas -> DIR/plan-none, with the
// comparison of the paper's Table 5; the figures of `render` -> DIR/render.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <unistd.h>

#include "climbcover/cloud/cloud_io.hpp"
#include "climbcover/core/error.hpp"
#include "climbcover/export/write_plan.hpp"
#include "climbcover/plan/planner.hpp"
#include "climbcover/prepare/prepare.hpp"
#include "render_cmd.hpp"

namespace climbcover::cli {
namespace fs = std::filesystem;
namespace {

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
                  [&](const fs::path& tmp) { writeLabelledCloud(tmp / "cloud.pcd", prepared.cloud); });

  struct Row {
    const char* name;
    PlanStatistics stats;
  };
  std::vector<Row> rows;
  std::vector<Plan> plans;  // kept for the figures
  // plans[0] is the default order's (demo/plan, the figures), then the
  // paper's two for Table 5.
  for (PlanOrder order : {PlanOrder::optimized, PlanOrder::areas, PlanOrder::none}) {
    PlannerSettings s;
    s.order = order;
    const fs::path target =
        dir / (order == PlanOrder::optimized ? "plan" : order == PlanOrder::areas ? "plan-areas" : "plan-none");
    out.progress("demo: plan --order " + std::string(name(order)) + " -> " + target.string());
    const Plan p = plan(prepared.assets.grid, s);
    io::PlanOutputOptions po;
    po.assets_dir = dir / "assets";
    io::writePlan(target, prepared.assets.grid, p, po);
    rows.push_back({order == PlanOrder::optimized ? "optimized order"
                    : order == PlanOrder::areas   ? "with sorting by areas"
                                                  : "without sorting by areas",
                    p.stats});
    plans.push_back(p);
  }
  out.progress("demo: render -> " + (dir / "render").string());
  render::RenderInput figures;
  figures.assets = &prepared.assets.grid;
  figures.cloud = &prepared.cloud;
  figures.plan = &plans[0];
  figures.plan_none = &plans[2];
  writeFigures(dir / "render", render::renderFigures(figures));
  const GridGeometry& g = prepared.assets.grid.geometry;
  std::printf("example aircraft: %d x %d grid (%.1f deg x %.2f m), %zu areas, %zu inspection segments\n", g.i_max,
              g.j_max, g.dtheta * 180 / M_PI, g.dz, rows[0].stats.areas, rows[0].stats.segments);
  // Robot time at the paper's 0.1 m/s (section 4.2), connecting included.
  constexpr double kSpeed = 0.1;
  std::printf("%-26s %10s %12s %12s %10s %10s\n", "", "path (m)", "connect (m)", "connect wp", "time (h)", "coverage");
  for (const Row& r : rows)
    std::printf("%-26s %10.1f %12.1f %12zu %10.2f %9.2f%%\n", r.name, r.stats.path_length_m, r.stats.connecting_length_m,
                r.stats.connecting_cells, r.stats.path_length_m / kSpeed / 3600.0,
                r.stats.coverage.free_cells
                    ? 100.0 * double(r.stats.coverage.covered_free_cells) / double(r.stats.coverage.free_cells)
                    : 100.0);
  std::printf("ratio areas/none: path %.2f, connecting waypoints %.2f (paper: 0.49 and 0.07)\n",
              rows[1].stats.path_length_m / rows[2].stats.path_length_m,
              double(rows[1].stats.connecting_cells) / double(std::max<std::size_t>(1, rows[2].stats.connecting_cells)));
  std::printf("ratio optimized/areas: connecting length %.2f, path %.2f\n",
              rows[0].stats.connecting_length_m / std::max(1e-9, rows[1].stats.connecting_length_m),
              rows[0].stats.path_length_m / rows[1].stats.path_length_m);
  std::printf("outputs: %s/assets, %s/plan (plan.png, path.csv, poses.csv, path.ply, plan.json), %s/plan-areas, %s/plan-none, %s/render (figures)\n",
              dir.string().c_str(), dir.string().c_str(), dir.string().c_str(), dir.string().c_str(), dir.string().c_str());
}

}  // namespace

void addDemo(CLI::App& app, Output& out) {
  auto o = std::make_shared<DemoOptions>();
  CLI::App* sub = app.add_subcommand("demo", "Prepare and plan the bundled example aircraft (optimized, areas and none: Table 5)");
  sub->add_option("-o,--output", o->output, "Folder for assets/, plan/, plan-areas/ and plan-none/")->capture_default_str();
  sub->add_option("--data", o->data, "Folder holding example/aircraft.obj (default: the bundled data)");
  sub->add_flag("-q,--quiet", out.quiet, "No progress on stderr");
  sub->callback([o, &out] { runDemo(*o, out); });
}

}  // namespace climbcover::cli
