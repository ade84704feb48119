#include "plan_cmd.hpp"

#include <chrono>
#include <cstdio>
#include <future>
#include <iostream>
#include <memory>
#include <optional>

#include "climbcover/core/error.hpp"
#include "climbcover/export/expected_coverage.hpp"
#include "climbcover/export/write_plan.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/io/imaging_plugin.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/segment/radius_guard.hpp"
#include "climbcover/plan/planner.hpp"
#include "options.hpp"

namespace climbcover::cli {
namespace {

struct PlanOptions {
  std::string assets, output, order = "optimized", start, spacing = "sensor";
  double sensor_width = PlannerSettings{}.sensor_width;
  double overlap = PlannerSettings{}.overlap, clearance = PlannerSettings{}.clearance;
  int delta_j = 0;
  bool delta_j_given = false, strict = false, timings = false;
  std::size_t max_cells = io::AssetLimits{}.max_cells;
};

// "i,j": two integer cell indices.
CellIndex parseCell(const std::string& text, const std::string& option) {
  const auto v = parseNumbers(text, 2, option);
  for (double x : v)
    if (x != double(int(x))) throw InputError(option + " " + text, "needs two whole cell indices i,j");
  return {int(v[0]), int(v[1])};
}

double percent(std::size_t part, std::size_t whole) { return whole ? 100.0 * double(part) / double(whole) : 100.0; }

// Unreachable segments are reported even with --quiet: they are a gap in
// the coverage, not progress.
void reportUnreachable(const GridGeometry& g, const Plan& p) {
  if (p.unreachable.empty()) return;
  const InspectionSegment& s = p.segments[std::size_t(p.unreachable.front())];
  std::fprintf(stderr,
               "warning: %zu inspection segments (%zu cells) cannot be reached from the start (%d, %d); the first at "
               "j = %d (z = %.3f m), rows %d..%d; see unreachable_segments in plan.json (--strict makes this an "
               "error)\n",
               p.unreachable.size(), p.stats.unreachable_cells, p.start.i, p.start.j, s.j, g.axial(s.j), s.i_first,
               s.i_last);
}

void printSummary(const GridGeometry& g, const Plan& p, const PlanOptions& o, double write_ms) {
  const PlanStatistics& s = p.stats;
  char source[128];
  if (p.spacing == PlanSpacing::sensor)
    std::snprintf(source, sizeof source, "spacing sensor: overlap %g m, clearance %g m", p.overlap, p.clearance);
  else if (o.delta_j_given)
    std::snprintf(source, sizeof source, "from --delta-j");
  else
    std::snprintf(source, sizeof source, "sensor %g m over dz %g m", p.sensor_width, g.dz);
  if (p.spacing == PlanSpacing::sensor)
    std::fprintf(stderr, "plan: %d x %d grid, %s, %zu lattice columns, order %s\n", g.i_max, g.j_max, source,
                 p.lattice.columns.size(), std::string(name(p.order)).c_str());
  else
    std::fprintf(stderr, "plan: %d x %d grid, delta_j %d (%s), order %s\n", g.i_max, g.j_max, p.delta_j, source,
                 std::string(name(p.order)).c_str());
  std::fprintf(stderr, "segments: %zu in %zu areas; start (%d, %d)\n", s.segments, s.areas, p.start.i, p.start.j);
  std::fprintf(stderr,
               "path: %.1f m = %.1f m inspecting + %.1f m on %zu border passes + %.1f m connecting; %zu inspect + %zu "
               "border + %zu connect waypoints\n",
               s.path_length_m, s.inspection_length_m, s.border_length_m, s.border_passes, s.connecting_length_m,
               s.inspection_cells, s.border_cells, s.connecting_cells);
  if (p.spacing == PlanSpacing::sensor)
    std::fprintf(stderr, "expected skin coverage (planner's sensor model): %.2f%% of %zu traversable cells, %.2f scans each\n",
                 percent(s.model_scanned_cells, s.model_traversable_cells), s.model_traversable_cells,
                 s.model_mean_multiplicity);
  std::fprintf(stderr, "coverage: %zu of %zu free cells (%.1f%%), %zu of %zu traversable cells (%.1f%%)\n",
               s.coverage.covered_free_cells, s.coverage.free_cells,
               percent(s.coverage.covered_free_cells, s.coverage.free_cells), s.coverage.covered_traversable_cells,
               s.coverage.traversable_cells, percent(s.coverage.covered_traversable_cells, s.coverage.traversable_cells));
  if (p.order == PlanOrder::optimized)
    std::fprintf(stderr, "tour: %zu areas, %zu searches settling %zu cells, %zu pairs by A*, %zu moves; connecting cost %.1f, lower bound %.1f (gap %.1f%%)\n", p.tour.clusters, p.tour.searches, p.tour.expanded, p.tour.exact_pairs, p.tour.iterations,
                 p.tour.cost, p.tour.lower_bound,
                 p.tour.lower_bound > 0 ? 100.0 * (p.tour.cost / p.tour.lower_bound - 1.0) : 0.0);
  if (p.order == PlanOrder::optimized && !p.borders.empty()) {
    const RoutePolishReport& r = p.polish;
    std::fprintf(stderr,
                 "route polish (with the border passes): connecting cost %.1f -> %.1f; %zu direction, %zu 2-opt and "
                 "%zu Or-opt moves, %zu searches%s\n",
                 r.cost_before, r.cost_after, r.orientation_moves, r.two_opt_moves, r.or_opt_moves, r.searches,
                 r.converged ? "" : " (budget reached)");
  }
  if (p.spacing == PlanSpacing::sensor) {
    const SeamTurnReport& r = p.seam_turns;
    std::fprintf(stderr, "seam: %zu stretches beside the seam no turn swept; %zu run ends turn about there (+%.1f cost)%s\n",
                 r.gaps, r.turns, r.added_cost,
                 r.left ? (", " + std::to_string(r.left) + " left").c_str() : "");
  }
  if (p.unreachable.empty()) std::fprintf(stderr, "unreachable: none\n");
  const PlanTimings& t = p.timings;
  std::fprintf(stderr,
               "time: grids %s, sampling %s, ordering %s (border passes %s, polish %s), connecting %s (seam turns %s), "
               "projection %s, total %s; "
               "write %s\n",
               formatMs(t.grids).c_str(), formatMs(t.sampling).c_str(), formatMs(t.ordering).c_str(),
               formatMs(t.borders).c_str(), formatMs(t.polish).c_str(),
               formatMs(t.connecting).c_str(), formatMs(t.seam_turns).c_str(), formatMs(t.projection).c_str(),
               formatMs(t.total).c_str(),
               formatMs(write_ms).c_str());
}

void runPlan(const PlanOptions& o, const Output& out) {
  PlannerSettings s;
  s.sensor_width = o.sensor_width;
  const auto spacing = parsePlanSpacing(o.spacing);
  if (!spacing)
    throw InputError("--spacing " + o.spacing,
                     "must be 'sensor' (footprints meet with --overlap) or 'paper' (the paper's delta_j)");
  s.spacing = *spacing;
  s.overlap = o.overlap;
  s.clearance = o.clearance;
  if (o.delta_j_given) s.delta_j = o.delta_j;
  const auto order = parsePlanOrder(o.order);
  if (!order) throw InputError("--order " + o.order, "must be 'optimized' (the cheapest tour over the areas, the default), 'areas' (Algorithm 1) or 'none' (sampling order)");
  s.order = *order;
  if (!o.start.empty()) s.start = parseCell(o.start, "--start");
  s.strict = o.strict;
  io::AtomicDir::checkReplaceable(o.output, io::planFolderKind());  // before the planning

  // Three things run beside the planner: plan.json's skin samples and the
  // guard's skin model of R (issue 17), which need the assets, and the
  // imaging plugin (OpenCV, for plan.png), mapped on another core. The two
  // threads start first and wait for the assets: dlopen holds the loader's
  // lock for the whole mapping (12-15 ms of CPU), and pthread_create takes
  // it for the new thread's TLS, so a thread started during the mapping
  // waited for it, and the planner with it (docs/performance.md).
  // Declared first, so destroyed last: the two threads read it until their
  // futures are destroyed (also when the planner throws).
  std::optional<io::AssetsFile> read;
  std::promise<const GridAssets*> assets_read;
  const std::shared_future<const GridAssets*> assets = assets_read.get_future().share();
  io::PlanOutputOptions po;
  po.skin = std::async(std::launch::async, [assets] { return io::expectedCoverageSkin(*assets.get()); }).share();
  std::future<RadiusGuard> guard_check = std::async(std::launch::async, [assets] { return checkRadius(*assets.get()); });
  const io::imaging::Preload imaging;
  io::AssetLimits limits;
  limits.max_cells = o.max_cells;
  try {
    read.emplace(io::readAssets(o.assets, limits));
  } catch (...) {
    assets_read.set_exception(std::current_exception());  // the two threads end at once
    throw;
  }
  const io::AssetsFile& a = *read;
  assets_read.set_value(&a.grid);
  out.progress("plan: " + std::to_string(a.grid.geometry.i_max) + " x " + std::to_string(a.grid.geometry.j_max) +
               " cells");
  // The planner names problems of the grid itself "assets"; the user needs
  // the folder they gave (e.g. "no free cell").
  const Plan p = [&] {
    try {
      return plan(a.grid, s);
    } catch (const InputError& e) {
      const std::string what = e.what();
      if (what.rfind("assets: ", 0) == 0) throw InputError(o.assets, what.substr(8));
      throw;
    }
  }();
  reportUnreachable(a.grid.geometry, p);
  // Full coverage of a surface with a wing in it is no full coverage of the
  // fuselage: say so whatever the assets' history (issue 17's guard).
  const RadiusGuard guard = guard_check.get();
  if (!guard.ok())
    std::fprintf(stderr, "warning: %s: %s; the coverage reported is of that surface, not of the fuselage skin\n",
                 o.assets.c_str(), guard.warning().c_str());
  out.progress("write: " + o.output);
  const auto t0 = std::chrono::steady_clock::now();
  po.timings = o.timings;
  po.assets_dir = o.assets;
  io::writePlan(o.output, a.grid, p, po);
  const double write_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (!out.quiet) printSummary(a.grid.geometry, p, o, write_ms);
  std::cout << o.output << "\n";
}

}  // namespace

void addPlan(CLI::App& app, Output& out) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan", "Plan the full-coverage inspection path on grid assets (paper sections 3.3 to 3.5)");
  sub->add_option("assets", o->assets, "Grid assets folder (what prepare wrote)")->required();
  sub->add_option("-o,--output", o->output, "Plan folder to write: path.csv, plan.json, plan.png, path.ply (replaced atomically)")
      ->required();
  sub->add_option("--sensor-width", o->sensor_width,
                  "Width the sensor scans on the surface, in metres: delta_j = floor(width / (2 dz))")
      ->capture_default_str();
  sub->add_option("--spacing", o->spacing,
                  "sensor: neighbouring footprints meet with --overlap on the skin, --clearance from obstacles, "
                  "border passes; paper: delta_j columns apart and delta_j from obstacles (the paper's, for "
                  "replication)")
      ->capture_default_str();
  sub->add_option("--overlap", o->overlap,
                  "Spacing sensor: metres by which neighbouring sensor footprints overlap (absorbs tracking error)")
      ->capture_default_str();
  sub->add_option("--clearance", o->clearance,
                  "Spacing sensor: metres on the skin from the robot's centre to any obstacle (half-width + margin)")
      ->capture_default_str();
  CLI::Option* dj = sub->add_option("--delta-j", o->delta_j,
                                    "Spacing paper: segment spacing and obstacle margin in cells (overrides "
                                    "--sensor-width; smaller than the sensor's leaves room for tracking errors)");
  sub->add_option("--order", o->order, "optimized: areas in the order, entry corner and direction of the cheapest tour found (docs/ordering.md); areas: by obstacle-bounded areas in index order (the paper's Algorithm 1); none: in sampling order")
      ->capture_default_str();
  sub->add_option("--start", o->start,
                  "Start cell i,j (default: the first segment of the largest free region); segments the robot "
                  "cannot reach from it are reported");
  sub->add_flag("--strict", o->strict, "Make unreachable segments an error (exit 2) instead of a warning");
  sub->add_flag("--timings", o->timings,
                "Also write the time per stage into plan.json (which then differs from run to run)");
  sub->add_option("--max-cells", o->max_cells, "Refuse grids with more cells than this")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_flag("-q,--quiet", out.quiet, "No progress or summary on stderr");
  sub->callback([o, dj, &out] {
    o->delta_j_given = dj->count() > 0;
    runPlan(*o, out);
  });
}

}  // namespace climbcover::cli
