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
  // Encode first: a failure here leaves nothing behind. The expected skin
  // coverage (plan.json) is the largest part and needs nothing the other
  // files need, so it runs on a second thread while they are encoded: the
  // same bytes, less wall time on a machine with a free core
  // (docs/performance.md, "Writes"). future::get() rethrows its errors.
  std::future<ExpectedCoverage> expected = std::async(std::launch::async, [&] {
    const std::shared_ptr<const skin::SkinSamples> skin =
        options.skin.valid() ? options.skin.get() : expectedCoverageSkin(assets);
    return expectedSkinCoverage(*skin, assets, plan.waypoints, plan.sensor_width);
  });
  const std::string csv = pathCsv(assets.geometry, plan);
  const std::string png = imaging::plugin().planPng(assets, plan);  // OpenCV: the plugin
  const std::string ply = pathPly(plan);
  const std::string poses = posesCsv(assets, plan);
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
  const std::string json = planJsonText(assets.geometry, plan, json_options);
  AtomicDir out(dir, planFolderKind());
  out.fill([&](const std::filesystem::path& tmp) {
    writeFile(tmp / kPathCsvFile, csv);
    writeFile(tmp / kPlanJsonFile, json);
    writeFile(tmp / kPlanPngFile, png);
    writeFile(tmp / kPathPlyFile, ply);
    writeFile(tmp / kPosesCsvFile, poses);
  });
  out.commit();
}

}  // namespace climbcover::io
