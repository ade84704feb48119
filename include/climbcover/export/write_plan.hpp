// The plan folder (output version 1): path.csv, poses.csv, plan.json,
// plan.png and path.ply, written through AtomicDir so that a failed or interrupted run
// leaves an existing folder untouched. Identical inputs give byte-identical
// files (plan.json leaves out the timings unless asked, see plan_json.hpp).
#pragma once
#include <filesystem>
#include <future>
#include <memory>

#include "climbcover/export/plan_json.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/plan/planner.hpp"

namespace climbcover::skin {
struct SkinSamples;
}

namespace climbcover::io {

struct PlanOutputOptions {
  bool timings = false;  // "timings_ms" in plan.json
  // The folder `assets` was read from (or written to). When given, plan.json
  // records it relative to the plan folder, with its grid.json's sha256, so
  // that render and track can find the assets again (plan_folder.hpp).
  std::filesystem::path assets_dir;
  // The expected coverage's skin samples (expectedCoverageSkin on the same
  // assets), when the caller has taken them already or is taking them on
  // another thread; else writePlan samples the skin itself.
  std::shared_future<std::shared_ptr<const skin::SkinSamples>> skin;
};

inline constexpr const char* kPathCsvFile = "path.csv";
inline constexpr const char* kPlanJsonFile = "plan.json";
inline constexpr const char* kPlanPngFile = "plan.png";
inline constexpr const char* kPathPlyFile = "path.ply";
// What `export` writes when asked to put its files into the plan folder
// (demo writes plan.glb there).
inline constexpr const char* kPlanGlbFile = "plan.glb";
inline constexpr const char* kPlanBagFile = "plan.bag";

// The files of a plan folder: the five above, poses.csv, track's
// track.csv and track.json, and export's plan.glb and plan.bag.
const FolderKind& planFolderKind();

// Encodes everything in memory, then writes the folder. Throws InputError
// naming the folder or file when it cannot be written, or when an existing
// `dir` holds anything but plan files (it is replaced whole).
void writePlan(const std::filesystem::path& dir, const GridAssets& assets, const Plan& plan,
               const PlanOutputOptions& options = {});

}  // namespace climbcover::io
