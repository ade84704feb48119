// plan.json (plan output version 1): the plan's settings and statistics.
//
//   {"format": "climbcover-plan", "version": 1,
//    "assets": {"path", "grid_sha256"}   (when known, see plan_folder.hpp),
//    "order", "delta_j",
//    "sensor_width", "spacing" ("sensor" | "paper"), "overlap", "clearance"
//    (spacing sensor), "start": {"i", "j"}, "areas", "segments",
//    "inspection_cells", "connecting_cells", "inspection_length_m",
//    "connecting_length_m", "path_length_m", "border_passes", "border_cells",
//    "border_length_m", "lattice_columns" (spacing sensor),
//    "coverage": {"free_cells", "covered_free_cells", "traversable_cells",
//                 "covered_traversable_cells"},
//    "expected_skin_coverage": {"model", "sample_spacing_m", "turn_step_deg", "skin_area_m2",
//        "scanned_area_m2", "scanned_share", "mean_multiplicity",
//        "area_by_passes_m2"} (written by writePlan),
//    "planner_scan_model": {"traversable_cells", "scanned_cells",
//        "mean_multiplicity"} (spacing sensor: sensor_footprint.hpp),
//    "seam_turns": {"unswept_stretches", "turns", "left", "added_cost"}
//        (spacing sensor: seam_turn.hpp),
//    "unreachable_cells",
//    "unreachable_segments": [{"segment", "j", "i_first", "i_last", "cells",
//                              "axial_m", "theta_first_rad", "theta_last_rad"}...],
//    "timings_ms": {"grids", "sampling", "ordering", "connecting",
//                   "projection", "borders", "polish", "seam_turns", "total"}}
//
// Determinism: the same inputs must give byte-identical files, and the
// timings are the only value that changes from run to run. So "timings_ms"
// is written only when asked for (`plan --timings`); without it the file
// depends on the inputs alone. Keys keep this order; the text is indented
// by 2 and ends with a newline.
#pragma once
#include <optional>

#include "climbcover/export/expected_coverage.hpp"
#include <nlohmann/json.hpp>
#include <string>

#include "climbcover/plan/planner.hpp"

namespace climbcover::io {

inline constexpr const char* kPlanFormat = "climbcover-plan";
inline constexpr int kPlanVersion = 1;

struct PlanJsonOptions {
  bool timings = false;  // add "timings_ms" (makes the file differ between runs)
  // "assets": the assets folder relative to the plan folder (generic form)
  // and the sha256 of its grid.json. Left out when assets_path is empty.
  std::string assets_path, assets_grid_sha256;
  // "expected_skin_coverage" (expected_coverage.hpp), left out when unset.
  std::optional<ExpectedCoverage> expected;
};

nlohmann::ordered_json planJson(const GridGeometry& geometry, const Plan& plan, const PlanJsonOptions& options = {});
std::string planJsonText(const GridGeometry& geometry, const Plan& plan, const PlanJsonOptions& options = {});

}  // namespace climbcover::io
