#include "climbcover/coverage/coverage_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

namespace climbcover::skin {
namespace {

using json = nlohmann::ordered_json;

// Rounded so that the text is short and the same value always prints the same.
double r6(double x) {
  const double r = std::round(x * 1e6) / 1e6;
  return r == 0 ? 0.0 : r;  // no -0
}

double percent(double part, double whole) { return whole > 0 ? r6(100 * part / whole) : 100.0; }

json runJson(const CoverageRun& run, const LabelTable& labels, bool list_patches) {
  const CoverageSummary& s = run.summary;
  json j;
  j["scanned_m2"] = r6(s.scanned_area_m2);
  j["scanned_percent"] = percent(s.scanned_area_m2, s.skin_area_m2);
  j["unscanned_m2"] = r6(s.area_by_passes[0]);
  json by;
  by["1"] = r6(s.area_by_passes[1]);
  by["2"] = r6(s.area_by_passes[2]);
  by["3"] = r6(s.area_by_passes[3]);
  by["4+"] = r6(s.area_by_passes[4]);
  j["scanned_m2_by_passes"] = by;
  j["mean_passes"] = r6(s.mean_passes);
  j["mean_passes_scanned"] = r6(s.mean_passes_scanned);
  j["sweeps"] = run.sweeps;
  j["scanning_travel_m"] = r6(run.scanning_travel_m);
  j["unscanned_patches"] = run.patches.size();
  if (!list_patches) return j;
  json list = json::array();
  for (std::size_t n = 0; n < run.patches.size() && n < kMaxListedPatches; ++n) {
    const UnscannedPatch& p = run.patches[n];
    json q;
    q["area_m2"] = r6(p.area_m2);
    q["samples"] = p.samples;
    q["theta"] = r6(p.theta);
    q["theta_deg"] = r6(p.theta * 180 / M_PI);
    q["axial"] = r6(p.axial);
    q["cell"] = {p.cell.i, p.cell.j};
    q["x"] = r6(p.position.x());
    q["y"] = r6(p.position.y());
    q["z"] = r6(p.position.z());
    q["nearest_obstacle"] = p.nearest_obstacle == label::kEmpty ? std::string("none") : labels.name(p.nearest_obstacle);
    q["obstacle_distance_m"] = r6(p.obstacle_distance_m);
    list.push_back(q);
  }
  j["patches_listed"] = list.size();
  j["patches"] = list;
  return j;
}

}  // namespace

std::string coverageJson(const CoverageReport& r, const LabelTable& labels) {
  json j;
  j["format"] = kCoverageFormat;
  j["version"] = kCoverageVersion;
  json skin;
  skin["source"] = r.skin_source;
  if (r.skin_source == "mesh") {
    skin["mesh"] = r.mesh_file;
    skin["mesh_sha256"] = r.mesh_sha256;
    skin["radius_tol_m"] = r6(r.radius_tol_m);
  }
  skin["spacing_m"] = r6(r.spacing_m);
  skin["samples"] = r.samples;
  if (r.mesh_stats) {
    skin["mesh_area_m2"] = r6(r.mesh_stats->mesh_area_m2);
    skin["not_skin_label_m2"] = r6(r.mesh_stats->rejected_label_m2);
    skin["not_skin_radius_m2"] = r6(r.mesh_stats->rejected_radius_m2);
  }
  j["skin"] = skin;
  json sensor;
  sensor["width_m"] = r6(r.sensor_width_m);
  sensor["poses"] = r.poses_source;
  sensor["pose_count"] = r.poses;
  j["sensor"] = sensor;
  j["traversable_skin_m2"] = r6(r.sensor_on.summary.skin_area_m2);
  j["sensor_on"] = runJson(r.sensor_on, labels, true);
  j["sensor_always_on"] = runJson(r.always_on, labels, false);
  json g;
  g["rule"] = "a cell is covered when an inspect waypoint of its row lies within delta_j columns";
  g["free_cells"] = r.grid.free_cells;
  g["covered_free_cells"] = r.grid.covered_free_cells;
  g["free_percent"] = percent(double(r.grid.covered_free_cells), double(r.grid.free_cells));
  g["traversable_cells"] = r.grid.traversable_cells;
  g["covered_traversable_cells"] = r.grid.covered_traversable_cells;
  g["traversable_percent"] = percent(double(r.grid.covered_traversable_cells), double(r.grid.traversable_cells));
  j["grid_coverage"] = g;
  return j.dump(2) + "\n";
}

}  // namespace climbcover::skin
