// `climbcover track PLAN_DIR`: the path-following simulation of issue 8
// (paper section 4.2) on a plan folder. Writes track.csv and track.json into
// PLAN_DIR (or -o DIR), the two together atomically, so `render PLAN_DIR` finds
// track.csv beside the plan it belongs to.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "climbcover/core/error.hpp"
#include "climbcover/export/plan_folder.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/track/simulation.hpp"
#include "climbcover/track/track_files.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace climbcover::cli {
namespace fs = std::filesystem;
namespace {

struct TrackOptions {
  std::string plan_dir, assets, output, formula = "arc";
  track::TrackSettings settings;
};

std::string duration(double s) {
  char buf[64];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%.0f s (%.1f h)", s, s / 3600);
  else
    std::snprintf(buf, sizeof buf, "%.1f s", s);
  return buf;
}

void printSummary(const track::TrackResult& r, std::size_t waypoints) {
  const double swept = r.free_cells ? 100.0 * double(r.swept_free_cells) / double(r.free_cells) : 100.0;
  const double planned = r.free_cells ? 100.0 * double(r.planned_free_cells) / double(r.free_cells) : 100.0;
  std::fprintf(stderr, "track: %zu waypoints in %s, %zu steps, %.1f m driven\n", waypoints, duration(r.time_s).c_str(),
               r.steps, r.distance_m);
  std::fprintf(stderr, "deviation from the path: mean %.2f mm, max %.2f mm (half the sensor: %.0f mm)\n",
               1000 * r.mean_deviation_m, 1000 * r.max_deviation_m, 500 * r.sensor_width);
  std::fprintf(stderr, "swept: %zu of %zu free cells (%.2f%%; the plan covers %.2f%%), seam crossings %zu\n",
               r.swept_free_cells, r.free_cells, swept, planned, r.seam_crossings);
  if (!r.worst.empty()) {
    const track::WorstPlace& w = r.worst.front();
    std::fprintf(stderr, "largest deviation: %.2f mm at t = %.1f s heading for waypoint %d, cell (%d, %d)\n",
                 1000 * w.deviation, w.time, w.waypoint, w.cell.i, w.cell.j);
  }
  // The bar for a trackable path, said even with --quiet.
  if (!(r.max_deviation_m < r.sensor_width / 2))
    std::fprintf(stderr, "warning: the robot strays more than half the sensor width from the path\n");
  if (swept < 99.0) std::fprintf(stderr, "warning: the sensor sweeps less than 99%% of the free cells\n");
}

void runTrack(TrackOptions o, const Output& out) {
  if (o.formula == "paper")
    o.settings.controller.formula = track::ArcFormula::paper;
  else if (o.formula != "arc")
    throw InputError("--formula " + o.formula, "must be 'arc' (a true arc length) or 'paper' (as printed)");
  track::checkSettings(o.settings);  // before the plan is read: a typo fails at once
  const fs::path plan_dir = o.plan_dir;
  // track.csv and track.json land together or not at all: the plan folder
  // is rewritten with the rest of it carried over; a folder of its own
  // (-o) is replaced whole, so it may hold nothing else (checked before the
  // simulation, not after).
  const io::FolderKind track_files{"a track folder", {track::kTrackCsvFile, track::kTrackJsonFile}};
  const auto [dir, in_plan] = planOutput(plan_dir, o.output, track_files);
  const io::PlanFolder folder = io::loadPlanFolder(plan_dir, o.assets);
  const track::TrackResult r = track::simulate(folder.assets, folder.plan, o.settings);
  const std::string csv = track::trackCsv(r), json = track::trackJson(r, o.settings);
  io::AtomicDir folder_out(dir, track_files, in_plan ? io::Existing::update : io::Existing::replace);
  folder_out.fill([&](const fs::path& tmp) {
    io::writeFile(tmp / track::kTrackCsvFile, csv);
    io::writeFile(tmp / track::kTrackJsonFile, json);
  });
  folder_out.commit();
  // An unfinished run still writes its files (completed: false), to show
  // where the robot stalled, but fails.
  if (!r.completed)
    throw InputError("--max-steps " + std::to_string(r.max_steps),
                     "reached: the robot got to waypoint " + std::to_string(r.last_target) + " of " +
                         std::to_string(folder.plan.waypoints.size()) + " after " + duration(r.time_s) +
                         "; raise --max-steps, or check --gain, --heading-threshold and --dt");
  if (!out.quiet) printSummary(r, folder.plan.waypoints.size());
  std::cout << (dir / track::kTrackCsvFile).string() << "\n";
}

}  // namespace

void addTrack(CLI::App& app, Output& out) {
  auto o = std::make_shared<TrackOptions>();
  track::TrackSettings& s = o->settings;
  // A row per 5 cm at the default speed: the demo's 11 h run in 12 MB, not 120.
  s.every = 10;
  CLI::App* sub = app.add_subcommand(
      "track", "Simulate a unicycle robot following a plan on the unfolded surface (paper section 4.2)");
  sub->add_option("plan", o->plan_dir, "Plan folder (what plan wrote); track.csv and track.json go into it")
      ->required();
  sub->add_option("--assets", o->assets, "Grid assets folder, when plan.json's recorded one has moved");
  sub->add_option("-o,--output", o->output, "Write track.csv and track.json into this folder instead (replaced as a whole)");
  sub->add_option("--speed", s.controller.speed, "Forward speed in m/s")->capture_default_str();
  sub->add_option("--gain", s.controller.gain, "Proportional heading gain K in 1/s (K * dt below 2)")
      ->capture_default_str();
  sub->add_option("--heading-threshold", s.controller.heading_threshold,
                  "Drive only when the heading error is below this, in radians")
      ->capture_default_str();
  sub->add_option("--dt", s.dt, "Time step in seconds")->capture_default_str();
  sub->add_option("--sensor-width", s.sensor_width, "Sensor line width in metres (default: the plan's)");
  sub->add_option("--reach", s.reach, "A waypoint is reached within this distance in metres (default: one step)");
  sub->add_option("--formula", o->formula,
                  "Unfolded arc in eq. (7) and the set-point: arc (one radius) or paper (rho_2 theta_2 - "
                  "rho_1 theta_1, as printed; see docs/tracking.md)")
      ->capture_default_str();
  sub->add_option("--lever", s.lever, "Distance of eq. (7)'s second point P2 along the robot's x axis, in metres")
      ->capture_default_str();
  sub->add_option("--every", s.every, "Write every N-th step to track.csv (and the last)")->capture_default_str();
  sub->add_option("--max-steps", s.max_steps, "Stop with an error after this many steps (default: 4x the expected)");
  sub->add_flag("-q,--quiet", out.quiet, "No progress or summary on stderr");
  sub->callback([o, &out] { runTrack(*o, out); });
}

}  // namespace climbcover::cli
