// `climbcover coverage PLAN_DIR`: skin coverage in m^2 (issue 12). The
// measurement is shared with `render` and `demo`, which draw and print it.
#pragma once
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "climbcover/coverage/coverage_json.hpp"
#include "climbcover/export/plan_folder.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/render/figure_set.hpp"
#include "commands.hpp"

namespace climbcover::cli {

struct CoverageOptions {
  bool track = false;        // poses from PLAN_DIR/track.csv
  std::string mesh;          // --mesh: the skin's mesh instead of grid.json's input
  std::string skin = "auto"; // auto | mesh | grid
  double sensor_width = std::nan("");  // NaN: the plan's (--sensor-width not given)
  double spacing = 0.03;     // m
  double radius_tol = 0.05;  // m
};

struct CoverageOutcome {
  skin::CoverageReport report;
  skin::SkinSamples skin;
  std::vector<std::uint16_t> passes;  // sensor on inspection segments
  std::string json;                   // coverage.json's bytes
};

// Throws InputError naming the file or option: a mesh that moved or does
// not match grid.json's sha256, a missing track.csv with `track`, a sensor
// width of 0 or wider than the aircraft.
CoverageOutcome measureCoverage(const io::PlanFolder& folder, const CoverageOptions& options, const Output& out);

// coverage.png and coverage3d.png (PNG bytes, by figure name).
std::vector<render::RenderedFile> coverageFigures(const io::PlanFolder& folder, const CoverageOutcome& outcome);

// coverage.json, coverage.png, coverage3d.png: what a coverage folder holds.
const io::FolderKind& coverageFolderKind();

// The options coverage.json was made with, to measure again (render).
CoverageOptions optionsFromCoverageJson(const std::filesystem::path& file);

}  // namespace climbcover::cli
