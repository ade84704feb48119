// coverage.json (coverage output version 1): what `climbcover coverage`
// measured, in a fixed key order and with numbers rounded to 1e-6, so the
// same inputs give the same bytes. See docs/coverage.md for every key.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "climbcover/coverage/patches.hpp"
#include "climbcover/coverage/skin_mesh.hpp"
#include "climbcover/coverage/summary.hpp"

namespace climbcover::skin {

inline constexpr const char* kCoverageJsonFile = "coverage.json";
inline constexpr const char* kCoverageFormat = "climbcover-coverage";
inline constexpr int kCoverageVersion = 1;
inline constexpr std::size_t kMaxListedPatches = 100;

struct CoverageRun {
  CoverageSummary summary;
  std::vector<UnscannedPatch> patches;  // largest first
  std::size_t sweeps = 0;
  double scanning_travel_m = 0;
};

// The plan's own figure (planner.hpp's CoverageCounts), beside the skin's.
struct GridCoverage {
  std::size_t free_cells = 0, covered_free_cells = 0;
  std::size_t traversable_cells = 0, covered_traversable_cells = 0;
};

struct CoverageReport {
  std::string skin_source;               // "mesh" or "grid"
  std::string mesh_file, mesh_sha256;    // when "mesh"
  std::optional<MeshSkinStats> mesh_stats;
  double spacing_m = 0, radius_tol_m = 0;
  std::size_t samples = 0;
  std::string poses_source;  // "plan" (path.csv's waypoints) or "track" (track.csv)
  std::size_t poses = 0;
  double sensor_width_m = 0;
  CoverageRun sensor_on, always_on;
  GridCoverage grid;
};

std::string coverageJson(const CoverageReport& report, const LabelTable& labels);

}  // namespace climbcover::skin
