// `climbcover coverage PLAN_DIR [--track] [--assets DIR] [--mesh FILE] [-o DIR]`:
// what the sensor scanned on the skin itself, in m^2 (issue 12). Reads the
// plan folder (re-planned, see plan_folder.hpp), the skin (the mesh grid.json
// names, checked by sha256, or the grid), the poses (the plan's waypoints or
// track.csv), and writes coverage.json, coverage.png and coverage3d.png into
// PLAN_DIR (the rest kept) or -o DIR (replaced whole).
#include "coverage_cmd.hpp"

#include "options.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "climbcover/core/error.hpp"
#include "climbcover/coverage/skin_mesh.hpp"
#include "climbcover/coverage/sweep.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/mesh/mesh_plugin.hpp"
#include "climbcover/io/imaging_plugin.hpp"
#include "climbcover/render/figure_set.hpp"
#include "climbcover/render/track_csv.hpp"

namespace climbcover::cli {
namespace fs = std::filesystem;
namespace {

constexpr const char* kTrackCsv = "track.csv";


// The mesh grid.json was prepared from, found and checked, or empty when the
// skin is to come from the grid.
fs::path skinMesh(const io::PlanFolder& f, const CoverageOptions& o, std::string& sha, std::string& rules) {
  if (o.skin != "auto" && o.skin != "mesh" && o.skin != "grid")
    throw InputError("--skin " + o.skin, "must be auto, mesh or grid");
  if (o.skin == "grid" && o.mesh.empty()) return {};
  const fs::path grid_json = f.assets_dir / "grid.json";
  const io::GridHeader h = io::parseGridJson(io::readFile(grid_json), grid_json.string());
  const nlohmann::json& src = h.source;
  const std::string kind = src.is_object() ? src.value("kind", std::string()) : std::string();
  const std::string input = src.is_object() ? src.value("input", std::string()) : std::string();
  sha = src.is_object() ? src.value("sha256", std::string()) : std::string();
  rules = src.is_object() ? src.value("rules", std::string()) : std::string();
  if (o.mesh.empty() && (kind != "mesh" || input.empty())) {
    if (o.skin == "mesh")
      throw InputError(grid_json.string(), "names no mesh (the assets come from a point cloud); pass --mesh FILE");
    return {};  // a cloud is no area: the grid's surface is the skin
  }
  fs::path mesh = o.mesh.empty() ? fs::path(input) : fs::path(o.mesh);
  std::error_code ec;
  if (o.mesh.empty() && mesh.is_relative() && !fs::exists(mesh, ec) && fs::exists(f.assets_dir / mesh, ec))
    mesh = f.assets_dir / mesh;
  const std::string name = o.mesh.empty() ? mesh.string() : "--mesh " + mesh.string();
  if (!fs::is_regular_file(mesh, ec))
    throw InputError(mesh.string(), "not found: " + grid_json.string() +
                                        " was prepared from it (moved?); pass --mesh FILE, or --skin grid");
  if (sha.empty()) throw InputError(grid_json.string(), "records no sha256 of its mesh; use --skin grid");
  if (io::sha256FileHex(mesh) != sha)
    throw InputError(name, "is not the mesh " + grid_json.string() +
                               " was prepared from (its sha256 differs: another mesh, grid or frame); prepare again "
                               "or use --skin grid");
  return mesh;
}

std::vector<skin::SensorPose> trackPoses(const io::PlanFolder& f) {
  const fs::path file = f.plan_dir / kTrackCsv;
  std::error_code ec;
  if (!fs::is_regular_file(file, ec))
    throw InputError(file.string(), "not found: --track needs the simulated track; run `climbcover track " +
                                        f.plan_dir.string() + "` first");
  const render::Track t = render::parseTrackCsv(io::readFile(file), file.string());
  const std::vector<Waypoint>& w = f.plan.waypoints;
  // Rows of track.csv closer than this are a turn in place (the controller
  // stops while it turns: the position is written unchanged, to 1e-6 m).
  constexpr double kInPlace = 1e-5;
  // The robot is on an inspection run while it drives from one scanning
  // waypoint to the next of the same run (its target is the second): an
  // inspection segment or a border pass, the rule posesFromWaypoints uses
  // for the plan (`scans`, waypoint.hpp).
  const auto on_segment = [&](long target) {
    if (target < 1 || std::size_t(target) >= w.size()) return false;
    const Waypoint &to = w[std::size_t(target)], &from = w[std::size_t(target) - 1];
    return scans(to.kind) && from.kind == to.kind && from.segment == to.segment;
  };
  std::vector<skin::SensorPose> poses;
  poses.reserve(t.samples.size());
  for (std::size_t n = 0; n < t.samples.size(); ++n) {
    const render::TrackSample& s = t.samples[n];
    if (s.waypoint < 0 || std::size_t(s.waypoint) >= w.size())
      throw InputError(file.string(), "row " + std::to_string(n + 2) + ": waypoint " + std::to_string(s.waypoint) +
                                          " is not in the plan's path (" + std::to_string(w.size()) + " waypoints)");
    skin::SensorPose p;
    p.position = s.position;
    const Eigen::Quaterniond q = s.orientation.normalized();
    p.normal = q * Eigen::Vector3d::UnitZ();
    p.heading = q * Eigen::Vector3d::UnitX();
    // The motion to the next row is made while heading for this row's
    // target (track writes a row wherever the target changes). The sensor
    // is on along a run's leg, and turning in place on a run's waypoint (the
    // one before the target), its first and last included: it goes off only
    // when the robot drives off the run, as posesFromWaypoints has it.
    const bool turning_on_run = n + 1 < t.samples.size() && s.waypoint >= 1 &&
                                scans(w[std::size_t(s.waypoint) - 1].kind) &&
                                (t.samples[n + 1].position - s.position).norm() < kInPlace;
    p.scan = on_segment(s.waypoint) || turning_on_run;
    poses.push_back(p);
  }
  return poses;
}

skin::CoverageRun run(const skin::SkinSamples& skin, const std::vector<skin::SensorPose>& poses,
                          const skin::SweepSettings& st, const GridAssets& assets, std::vector<std::uint16_t>* keep) {
  skin::SweepResult r = skin::countPasses(skin, poses, st);
  skin::CoverageRun out;
  out.summary = skin::summarize(skin, r.passes);
  out.patches = skin::unscannedPatches(skin, r.passes, assets);
  out.sweeps = r.sweeps;
  out.scanning_travel_m = r.scanning_travel_m;
  if (keep) *keep = std::move(r.passes);
  return out;
}

void printSummary(const skin::CoverageReport& r) {
  const auto line = [](const char* what, const skin::CoverageRun& run) {
    const skin::CoverageSummary& s = run.summary;
    std::fprintf(stderr,
                 "%s: %.2f of %.2f m2 scanned (%.2f%%); once %.2f, twice %.2f, 3x %.2f, 4x+ %.2f m2; mean passes "
                 "%.2f; %zu unscanned patches\n",
                 what, s.scanned_area_m2, s.skin_area_m2, 100 * s.scanned_share, s.area_by_passes[1],
                 s.area_by_passes[2], s.area_by_passes[3], s.area_by_passes[4], s.mean_passes_scanned,
                 run.patches.size());
  };
  std::fprintf(stderr, "coverage: skin from the %s (%zu samples at %.3f m), poses from %s (%zu), sensor %.2f m\n",
               r.skin_source.c_str(), r.samples, r.spacing_m, r.poses_source == "track" ? "track.csv" : "the plan",
               r.poses, r.sensor_width_m);
  line("sensor on runs (segments, border passes, their turns)", r.sensor_on);
  line("sensor always on", r.always_on);
  const auto& g = r.grid;
  std::fprintf(stderr, "the grid's own count: %.2f%% of free cells, %.2f%% of traversable cells\n",
               g.free_cells ? 100.0 * double(g.covered_free_cells) / double(g.free_cells) : 100.0,
               g.traversable_cells ? 100.0 * double(g.covered_traversable_cells) / double(g.traversable_cells) : 100.0);
  for (std::size_t n = 0; n < r.sensor_on.patches.size() && n < 3; ++n) {
    const skin::UnscannedPatch& p = r.sensor_on.patches[n];
    std::fprintf(stderr, "  unscanned patch %zu: %.3f m2 at theta %.1f deg, z %.2f m (cell %d, %d)\n", n + 1,
                 p.area_m2, p.theta * 180 / M_PI, p.axial, p.cell.i, p.cell.j);
  }
}

}  // namespace

const io::FolderKind& coverageFolderKind() {
  static const io::FolderKind k{"a coverage folder", {skin::kCoverageJsonFile, "coverage.png", "coverage3d.png"}};
  return k;
}

CoverageOutcome measureCoverage(const io::PlanFolder& f, const CoverageOptions& o, const Output& out) {
  if (!(o.spacing > 0) || !std::isfinite(o.spacing)) throw InputError("--spacing", "must be a positive length in metres");
  skin::SweepSettings st;
  st.threads = 2;  // the same passes as one thread (sweep.hpp), on the machine's two cores
  st.sensor_width = std::isnan(o.sensor_width) ? f.plan.sensor_width : o.sensor_width;
  if (!(st.sensor_width > 0) || !std::isfinite(st.sensor_width))
    throw InputError("--sensor-width", "must be a positive width in metres");
  const std::vector<skin::SensorPose> poses =
      o.track ? trackPoses(f) : skin::posesFromWaypoints(f.assets, f.plan.waypoints);

  CoverageOutcome r;
  skin::CoverageReport& rep = r.report;
  std::string sha, rules_name;
  const fs::path mesh_file = skinMesh(f, o, sha, rules_name);
  const skin::SkinSamplingSettings sampling{o.spacing, 1};
  if (!mesh_file.empty()) {
    out.progress("coverage: reading " + mesh_file.string());
    std::error_code ec;
    // The rules only drop parts here (labels are the grid's); without the
    // recorded rules file, keep the built-in ones.
    const Rules rules =
        !rules_name.empty() && rules_name != "built-in" && fs::exists(rules_name, ec) ? Rules::load(rules_name) : Rules::builtin();
    const LabelledMesh mesh = mesh_plugin::importMesh(mesh_file, rules);
    skin::MeshSkinStats stats;
    r.skin = skin::skinFromMesh(mesh, f.assets, {sampling, o.radius_tol}, &stats);
    rep.skin_source = "mesh";
    rep.mesh_file = mesh_file.filename().string();
    rep.mesh_sha256 = sha;
    rep.mesh_stats = stats;
    rep.radius_tol_m = o.radius_tol;
  } else {
    r.skin = skin::skinFromGrid(f.assets, sampling);
    rep.skin_source = "grid";
  }
  rep.spacing_m = o.spacing;
  rep.samples = r.skin.size();
  rep.poses_source = o.track ? "track" : "plan";
  rep.poses = poses.size();
  rep.sensor_width_m = st.sensor_width;
  rep.sensor_on = run(r.skin, poses, st, f.assets, &r.passes);
  st.always_on = true;
  rep.always_on = run(r.skin, poses, st, f.assets, nullptr);
  const CoverageCounts& c = f.plan.stats.coverage;
  rep.grid = {c.free_cells, c.covered_free_cells, c.traversable_cells, c.covered_traversable_cells};
  r.json = skin::coverageJson(rep, f.assets.labels);
  return r;
}

std::vector<render::RenderedFile> coverageFigures(const io::PlanFolder& f, const CoverageOutcome& c) {
  return io::imaging::plugin().coverageFigures(f.assets, c.skin, c.passes, c.report);
}

CoverageOptions optionsFromCoverageJson(const fs::path& file) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(io::readFile(file));
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string(), "not valid JSON (written by `climbcover coverage`?)");
  }
  if (!j.is_object() || j.value("format", std::string()) != skin::kCoverageFormat)
    throw InputError(file.string(), std::string("not a coverage file (\"format\" must be \"") + skin::kCoverageFormat + "\")");
  CoverageOptions o;
  try {
    o.track = j.at("sensor").at("poses").get<std::string>() == "track";
    o.sensor_width = j.at("sensor").at("width_m").get<double>();
    o.skin = j.at("skin").at("source").get<std::string>();
    o.spacing = j.at("skin").at("spacing_m").get<double>();
    if (o.skin == "mesh") o.radius_tol = j.at("skin").at("radius_tol_m").get<double>();
  } catch (const nlohmann::json::exception&) {
    throw InputError(file.string(), "lacks the settings it was made with (sensor, skin)");
  }
  return o;
}

namespace {

struct CoverageCli {
  std::string plan_dir, assets, output;
  CoverageOptions options;
};

void runCoverage(const CoverageCli& o, const Output& out) {
  const fs::path plan_dir = o.plan_dir;
  const auto [dir, in_plan] = planOutput(plan_dir, o.output, coverageFolderKind());
  const io::PlanFolder folder = io::loadPlanFolder(plan_dir, o.assets);
  const CoverageOutcome c = measureCoverage(folder, o.options, out);
  const auto figures = coverageFigures(folder, c);
  io::AtomicDir folder_out(dir, coverageFolderKind(), in_plan ? io::Existing::update : io::Existing::replace);
  folder_out.fill([&](const fs::path& tmp) {
    io::writeFile(tmp / skin::kCoverageJsonFile, c.json);
    for (const render::RenderedFile& fig : figures) io::writeFile(tmp / (fig.name + ".png"), fig.png);
  });
  folder_out.commit();
  if (!out.quiet) printSummary(c.report);
  std::cout << (dir / skin::kCoverageJsonFile).string() << "\n";
}

}  // namespace

void addCoverage(CLI::App& app, Output& out) {
  auto o = std::make_shared<CoverageCli>();
  CoverageOptions& s = o->options;
  CLI::App* sub = app.add_subcommand("coverage", "Skin coverage in m2: what the sensor scanned on the real skin, and how often");
  sub->add_option("plan", o->plan_dir, "Plan folder (what plan wrote); coverage.json and the figures go into it")->required();
  sub->add_flag("--track", s.track, "Sweep the simulated robot's poses (PLAN/track.csv) instead of the plan's waypoints");
  sub->add_option("--assets", o->assets, "Grid assets folder, when plan.json's recorded one has moved");
  sub->add_option("--mesh", s.mesh, "The mesh prepare read, when grid.json's recorded path has moved (sha256 checked)");
  sub->add_option("--skin", s.skin, "Skin from: auto (the mesh when grid.json names one), mesh, grid")->capture_default_str();
  sub->add_option("--sensor-width", s.sensor_width, "Sensor line width in metres (default: the plan's)");
  sub->add_option("--spacing", s.spacing, "Skin sample spacing in metres")->capture_default_str();
  sub->add_option("--radius-tol", s.radius_tol, "Mesh skin: largest distance from the grid's R, metres")->capture_default_str();
  sub->add_option("-o,--output", o->output, "Write into this folder instead (replaced as a whole)");
  sub->add_flag("-q,--quiet", out.quiet, "No summary on stderr");
  sub->callback([o, &out] { runCoverage(*o, out); });
}

}  // namespace climbcover::cli
