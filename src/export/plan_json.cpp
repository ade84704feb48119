#include "climbcover/export/plan_json.hpp"

namespace climbcover::io {

nlohmann::ordered_json planJson(const GridGeometry& g, const Plan& p, const PlanJsonOptions& options) {
  const PlanStatistics& s = p.stats;
  nlohmann::ordered_json j;
  j["format"] = kPlanFormat;
  j["version"] = kPlanVersion;
  if (!options.assets_path.empty())
    j["assets"] = {{"path", options.assets_path}, {"grid_sha256", options.assets_grid_sha256}};
  j["order"] = std::string(name(p.order));
  j["delta_j"] = p.delta_j;
  j["sensor_width"] = p.sensor_width;
  j["spacing"] = std::string(name(p.spacing));
  if (p.spacing == PlanSpacing::sensor) {
    j["overlap"] = p.overlap;
    j["clearance"] = p.clearance;
  }
  j["start"] = {{"i", p.start.i}, {"j", p.start.j}};
  j["areas"] = s.areas;
  j["segments"] = s.segments;
  j["inspection_cells"] = s.inspection_cells;
  j["connecting_cells"] = s.connecting_cells;
  j["inspection_length_m"] = s.inspection_length_m;
  j["connecting_length_m"] = s.connecting_length_m;
  j["path_length_m"] = s.path_length_m;
  if (p.spacing == PlanSpacing::sensor) {
    j["border_passes"] = s.border_passes;
    j["border_cells"] = s.border_cells;
    j["border_length_m"] = s.border_length_m;
    j["lattice_columns"] = p.lattice.columns.size();
  }
  j["coverage"] = {{"free_cells", s.coverage.free_cells},
                   {"covered_free_cells", s.coverage.covered_free_cells},
                   {"traversable_cells", s.coverage.traversable_cells},
                   {"covered_traversable_cells", s.coverage.covered_traversable_cells}};
  if (options.expected) {
    const ExpectedCoverage& e = *options.expected;
    j["expected_skin_coverage"] = {{"model",
                                    "coverage: skin samples from the grid, sensor line of 3 points swept along the "
                                    "waypoints, on along runs and their turns"},
                                   {"sample_spacing_m", e.sample_spacing_m},
                                   {"turn_step_deg", e.turn_step_deg},
                                   {"skin_area_m2", e.skin_area_m2},
                                   {"scanned_area_m2", e.scanned_area_m2},
                                   {"scanned_share", e.scanned_share},
                                   {"mean_multiplicity", e.mean_multiplicity},
                                   {"area_by_passes_m2", e.area_by_passes}};
  }
  if (p.spacing == PlanSpacing::sensor)
    j["planner_scan_model"] = {
        {"traversable_cells", s.model_traversable_cells},
        {"scanned_cells", s.model_scanned_cells},
        {"mean_multiplicity", s.model_mean_multiplicity}};
  if (p.spacing == PlanSpacing::sensor)
    j["seam_turns"] = {{"unswept_stretches", p.seam_turns.gaps},
                       {"turns", p.seam_turns.turns},
                       {"left", p.seam_turns.left},
                       {"added_cost", p.seam_turns.added_cost}};
  j["unreachable_cells"] = s.unreachable_cells;
  nlohmann::ordered_json unreachable = nlohmann::ordered_json::array();
  for (int k : p.unreachable) {
    const InspectionSegment& seg = p.segments[std::size_t(k)];
    unreachable.push_back({{"segment", k},
                           {"j", seg.j},
                           {"i_first", seg.i_first},
                           {"i_last", seg.i_last},
                           {"cells", seg.cells()},
                           {"axial_m", g.axial(seg.j)},
                           {"theta_first_rad", g.theta(seg.i_first)},
                           {"theta_last_rad", g.theta(seg.i_last)}});
  }
  j["unreachable_segments"] = std::move(unreachable);
  if (p.order == PlanOrder::optimized) {
    // The optimiser's own figures, in A* cost units (eq. 4: index steps
    // weighted by w), the quantity it minimises: the tour's connecting cost,
    // a lower bound on any visiting order's, and the gap between them.
    const TourStatistics& t = p.tour;
    j["tour"] = {{"clusters", t.clusters},
                 {"connecting_cost", t.cost},
                 {"lower_bound", t.lower_bound},
                 {"gap", t.lower_bound > 0 ? t.cost / t.lower_bound - 1.0 : 0.0},
                 {"iterations", t.iterations},
                 {"converged", t.converged},
                 {"free_start", t.free_start}};
  }
  if (options.timings) {
    const PlanTimings& t = p.timings;
    j["timings_ms"] = {{"grids", t.grids},           {"sampling", t.sampling},     {"ordering", t.ordering},
                       {"connecting", t.connecting}, {"projection", t.projection}, {"borders", t.borders},
                       {"polish", t.polish},         {"seam_turns", t.seam_turns},
                       {"total", t.total}};
  }
  return j;
}

std::string planJsonText(const GridGeometry& g, const Plan& p, const PlanJsonOptions& options) {
  return planJson(g, p, options).dump(2) + "\n";
}

}  // namespace climbcover::io
