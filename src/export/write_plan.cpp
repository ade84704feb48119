#include "climbcover/export/write_plan.hpp"

#include "climbcover/export/path_csv.hpp"
#include "climbcover/export/path_ply.hpp"
#include "climbcover/export/plan_png.hpp"
#include "climbcover/io/atomic_dir.hpp"

namespace climbcover::io {

void writePlan(const std::filesystem::path& dir, const GridAssets& assets, const Plan& plan,
               const PlanOutputOptions& options) {
  // Encode first: a failure here leaves nothing behind.
  const std::string csv = pathCsv(assets.geometry, plan);
  const std::string json = planJsonText(assets.geometry, plan, {options.timings});
  const std::string png = planPng(assets, plan);
  const std::string ply = pathPly(plan);
  AtomicDir out(dir);
  writeFile(out.path() / kPathCsvFile, csv);
  writeFile(out.path() / kPlanJsonFile, json);
  writeFile(out.path() / kPlanPngFile, png);
  writeFile(out.path() / kPathPlyFile, ply);
  out.commit();
}

}  // namespace climbcover::io
