#include "climbcover/export/write_plan.hpp"

#include <future>

#include "climbcover/export/expected_coverage.hpp"
#include "climbcover/export/path_csv.hpp"
#include "climbcover/export/path_ply.hpp"
#include "climbcover/io/imaging_plugin.hpp"
#include "climbcover/export/poses_csv.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "climbcover/track/track_files.hpp"

namespace climbcover::io {

const FolderKind& planFolderKind() {
  static const FolderKind kind{"a plan folder",
                               {kPathCsvFile, kPlanJsonFile, kPlanPngFile, kPathPlyFile, kPosesCsvFile,
                                track::kTrackCsvFile, track::kTrackJsonFile, kPlanGlbFile, kPlanBagFile}};
  return kind;
}

void writePlan(const std::filesystem::path& dir, const GridAssets& assets, const Plan& plan,
               const PlanOutputOptions& options) {
  // The expected skin coverage (plan.json) is the largest part and needs
  // nothing the other files need, so it runs on a second thread while they
  // are encoded and written: the same bytes, less wall time on a machine
  // with a free core (docs/performance.md, "Writes"). Each file goes into
  // the temporary folder as soon as it is encoded, so that its write-back
  // runs while the coverage is still being swept; a failure anywhere leaves
  // nothing behind (the temporary folder goes with `out`), and
  // future::get() rethrows the coverage's errors.
  std::future<ExpectedCoverage> expected = std::async(std::launch::async, [&] {
    const std::shared_ptr<const skin::SkinSamples> skin =
        options.skin.valid() ? options.skin.get() : expectedCoverageSkin(assets);
    return expectedSkinCoverage(*skin, assets, plan.waypoints, plan.sensor_width);
  });
  AtomicDir out(dir, planFolderKind());
  const auto put = [&out](const char* name, const std::string& data) {
    out.fill([&](const std::filesystem::path& tmp) { writeFile(tmp / name, data); });
  };
  put(kPathCsvFile, pathCsv(assets.geometry, plan));
  put(kPlanPngFile, imaging::plugin().planPng(assets, plan));  // OpenCV: the plugin
  put(kPathPlyFile, pathPly(plan));
  put(kPosesCsvFile, posesCsv(assets, plan));
  PlanJsonOptions json_options;
  json_options.timings = options.timings;
  if (!options.assets_dir.empty()) {
    // Relative, so that a plan folder and its assets move together; generic
    // separators, so that the file does not depend on the platform.
    namespace fs = std::filesystem;
    const fs::path rel = fs::weakly_canonical(options.assets_dir).lexically_relative(fs::weakly_canonical(dir));
    json_options.assets_path = rel.empty() ? fs::absolute(options.assets_dir).generic_string() : rel.generic_string();
    json_options.assets_grid_sha256 = sha256FileHex(options.assets_dir / "grid.json");
  }
  json_options.expected = expected.get();
  put(kPlanJsonFile, planJsonText(assets.geometry, plan, json_options));
  out.commit();
}

}  // namespace climbcover::io
