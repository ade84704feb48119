// Reading a plan folder back (for `render`, `track` and anything else that
// starts from PLAN_DIR). A plan folder does not store the decomposition
// (areas, segments, connections), only the path; but the planner is
// deterministic and takes milliseconds, so the loader re-plans from the
// recorded assets and settings and checks that the result reproduces the
// folder's path.csv byte for byte. The caller then has the full Plan.
//
// plan.json records (since output version 1, key "assets"):
//   "assets": {"path": <assets folder relative to the plan folder>,
//              "grid_sha256": <sha256 of that folder's grid.json>}
// so a plan folder and its assets can be moved together.
#pragma once
#include <filesystem>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/planner.hpp"

namespace climbcover::io {

struct PlanFolder {
  std::filesystem::path plan_dir, assets_dir;
  GridAssets assets;
  PlannerSettings settings;  // as recorded in plan.json (order, delta_j, sensor_width, start)
  Plan plan;                 // re-planned; reproduces plan_dir/path.csv
};

// True when `dir` holds a plan.json (a plan folder, not an assets folder).
bool isPlanFolder(const std::filesystem::path& dir);

// Throws InputError naming the file when plan.json is missing or broken, the
// assets cannot be found (pass `assets_override`), their grid.json differs
// from the one the plan was made from, or the re-plan does not reproduce
// path.csv (the folder was edited, or made by another version).
PlanFolder loadPlanFolder(const std::filesystem::path& plan_dir,
                          const std::filesystem::path& assets_override = {});

}  // namespace climbcover::io
