// `climbcover prepare INPUT -o ASSETS_DIR` and `climbcover densify MESH -o CLOUD`.
#include <cstdio>
#include <iostream>
#include <memory>

#include "climbcover/cloud/cloud_plugin.hpp"
#include "climbcover/core/error.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/prepare/prepare.hpp"
#include "commands.hpp"
#include "options.hpp"

namespace climbcover::cli {
namespace fs = std::filesystem;
namespace {

struct PrepareOptions {
  std::string input, output, axis = "auto", up, origin, z_range, surface = "paper", tie_break = "majority",
      segment = "auto";
  PrepareSettings s;
  bool strict = false;
};

// Options shared by prepare and densify (the grid resolution sets the
// default edge length of densify too).
void addCommonOptions(CLI::App* sub, PrepareOptions& o) {
  sub->add_option("--rules", o.s.rules, "Rules file (YAML) mapping part names to labels; default: built-in rules");
  sub->add_option("--dtheta-deg", o.s.unfold.dtheta_deg, "Angular resolution in degrees (rounded to divide 360)")
      ->capture_default_str();
  sub->add_option("--dz", o.s.unfold.dz, "Axial resolution in metres")->capture_default_str();
  sub->add_option("--max-edge", o.s.max_edge,
                  "Densify: split edges longer than this (m); default half the smaller of dz and rho_max*dtheta");
  sub->add_option("--axis", o.axis, "Fuselage axis: auto (the barrel's axis, fitted to cross-section centres), x, -x, y, -y, z, -z or ax,ay,az")
      ->capture_default_str();
  sub->add_option("--up", o.up, "Up direction: x, -x, y, ..., or x,y,z (default +y, or +z when the axis is along y)");
  sub->add_option("--origin", o.origin, "A point x,y,z on the axis (default: on the barrel's centre line)");
  sub->add_option("--segment", o.segment,
                  "auto: rules' labels, geometry inside unnamed and appendage-carrying skin parts; geometry: part names "
                  "ignored; rules: the rules alone")
      ->capture_default_str();
  sub->add_option("--max-triangles", o.s.max_triangles, "Refuse meshes with more triangles")->capture_default_str();
}

// --up takes what --axis takes, but a direction only: "x", "-y", "+z" or x,y,z.
Eigen::Vector3d parseUp(const std::string& text) {
  const std::string what = "'" + text + "' is not x, +x, -x, y, +y, -y, z, +z, -z or a vector x,y,z";
  AxisSpec a;
  try {
    a = AxisSpec::parse(text);
  } catch (const InputError&) {
    throw InputError("--up", what);
  }
  if (a.choice == AxisChoice::kAuto) throw InputError("--up", what);
  return a.vector;
}

void applyCommon(PrepareOptions& o) {
  o.s.frame.axis = AxisSpec::parse(o.axis);
  o.s.segment.mode = parseSegmentMode(o.segment);
  if (!o.up.empty()) o.s.frame.up = parseUp(o.up);
  if (!o.origin.empty()) o.s.frame.origin = parseVector3(o.origin, "--origin");
}

void printSummary(const PrepareResult& r) {
  const GridGeometry& g = r.assets.grid.geometry;
  const UnfoldReport& u = r.report;
  std::fprintf(stderr, "grid: %d x %d cells (theta x axis), %.4g deg x %.4g m, axial %.2f .. %.2f m\n", g.i_max, g.j_max,
               g.dtheta * 180 / M_PI, g.dz, g.z_min, g.z_min + g.j_max * g.dz);
  std::fprintf(stderr, "cloud: %zu points; attached-part points dropped off the skin: %zu; attach tol %.3f m\n",
               r.cloud.size(), u.points_off_skin, u.attach_tol);
  for (const LabelInfo& l : r.assets.grid.labels.all())
    if (u.cells_per_label[l.id] > 0)
      std::fprintf(stderr, "  %-16s %8zu cells (%5.1f%%)%s\n", l.name.c_str(), u.cells_per_label[l.id],
                   100.0 * double(u.cells_per_label[l.id]) / double(g.cells()), l.traversable ? "  traversable" : "");
  std::fprintf(stderr, "footprints: %zu cells, %zu enclosed cells filled; holes: %zu filled, %zu left empty\n",
               u.footprint_cells, u.enclosed_cells_filled, u.holes_filled, u.holes_left_empty);
  std::string t;
  for (const StepTime& s : r.timings) t += (t.empty() ? "" : ", ") + s.step + " " + formatMs(s.ms);
  std::fprintf(stderr, "time: %s\n", t.c_str());
}

void runPrepare(PrepareOptions& o, const Output& out) {
  applyCommon(o);
  o.s.surface = parseSurfaceMode(o.surface);
  o.s.unfold.tie_break = parseTieBreak(o.tie_break);
  if (!o.z_range.empty()) {
    const auto v = parseNumbers(o.z_range, 2, "--z-range");
    o.s.unfold.z_range = std::array<double, 2>{v[0], v[1]};
  }
  // Refuse a folder that is not ours before minutes of work, not after.
  io::AtomicDir::checkReplaceable(o.output, io::assetsFolderKind());
  const PrepareResult r = prepare(o.input, o.s, [&](const std::string& s) { out.progress(s); });
  if (!r.guard.ok()) {
    // Before writing: with --strict the previous assets stay untouched.
    if (o.strict) throw InputError(o.input, r.guard.warning() + " (--strict)");
    std::fprintf(stderr, "warning: %s: %s\n", o.input.c_str(), r.guard.warning().c_str());
  }
  out.progress("write: " + o.output);
  // cloud.pcd goes into the same atomic folder as the grid assets.
  io::writeAssets(o.output, r.assets, [&](const fs::path& dir) { cloud::writeLabelledCloud(dir / "cloud.pcd", r.cloud); });
  if (!out.quiet) printSummary(r);
  std::cout << o.output << "\n";
}

void runDensify(PrepareOptions& o, const Output& out) {
  applyCommon(o);
  if (isPointCloudFile(o.input)) throw InputError(o.input, "is a point cloud already; densify takes a mesh");
  DenseMesh d = importAndDensify(o.input, o.s, [&](const std::string& s) { out.progress(s); }, nullptr);
  cloud::writeLabelledCloud(o.output, d.cloud);
  out.progress("densify: wrote " + std::to_string(d.cloud.size()) + " labelled points (max edge " +
               std::to_string(d.max_edge) + " m) to " + o.output);
}

}  // namespace

void addPrepare(CLI::App& app, Output& out) {
  auto o = std::make_shared<PrepareOptions>();
  CLI::App* sub = app.add_subcommand(
      "prepare", "Unfold a mesh (with rules) or a point cloud (labelled, or a scan) into grid assets (paper section 3.2)");
  sub->add_option("input", o->input, "Mesh (any assimp format) or point cloud (.pcd, or a .ply without faces); a cloud without a label field is segmented")
      ->required();
  sub->add_option("-o,--output", o->output, "Assets folder to write (replaced atomically)")->required();
  addCommonOptions(sub, *o);
  sub->add_option("--seam-deg", o->s.unfold.seam_deg, "Where the theta discontinuity lies, in degrees")
      ->capture_default_str();
  sub->add_option("--z-range", o->z_range, "Axial range z0,z1 in metres (default: the fuselage's extent)");
  sub->add_option("--surface", o->surface,
                  "paper: largest radius per cell (the paper's rule); exact: ray through each cell centre")
      ->capture_default_str();
  sub->add_option("--attach-tol", o->s.unfold.attach_tol,
                  "Keep attached-part points within this distance of the skin (m); default one cell");
  sub->add_option("--tie-break", o->tie_break, "Equal radii: majority (paper) or obstacle")->capture_default_str();
  sub->add_option("--max-cells", o->s.unfold.max_cells, "Refuse grids with more cells")->capture_default_str();
  sub->add_flag("--strict", o->strict, "Exit 2 (writing nothing) when R jumps off the skin (an appendage read as skin)");
  sub->add_flag("-q,--quiet", out.quiet, "No progress or summary on stderr");
  sub->callback([o, &out] { runPrepare(*o, out); });

  auto d = std::make_shared<PrepareOptions>();
  CLI::App* dens = app.add_subcommand(
      "densify", "Write a mesh's densified, labelled point cloud (.pcd or .ply) for labelling in CloudCompare");
  dens->add_option("mesh", d->input, "Mesh file")->required();
  dens->add_option("-o,--output", d->output, "Cloud file to write (.pcd or .ply)")->required();
  addCommonOptions(dens, *d);
  dens->add_flag("-q,--quiet", out.quiet, "No progress on stderr");
  dens->callback([d, &out] { runDensify(*d, out); });
}

}  // namespace climbcover::cli
