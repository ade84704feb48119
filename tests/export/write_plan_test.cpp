#include "climbcover/export/write_plan.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "climbcover/core/error.hpp"
#include "climbcover/export/path_csv.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;
namespace fs = std::filesystem;

namespace {

fs::path scratch(const std::string& name) {
  // A parent folder of its own per test: the tests check it for leftover
  // temporary folders, and ctest runs them in parallel.
  const fs::path parent = fs::path(CLIMBCOVER_BINARY_DIR) / "test_export_tmp" / name;
  fs::remove_all(parent);
  fs::create_directories(parent);
  return parent / "out";
}

}  // namespace

TEST(WritePlan, WritesTheFourFilesAndReplacesAtomically) {
  const GridAssets a = exportAssets();
  const Plan p = exportPlan(a);
  const fs::path dir = scratch("plan");
  io::writePlan(dir, a, p);
  for (const char* f : {io::kPathCsvFile, io::kPlanJsonFile, io::kPlanPngFile, io::kPathPlyFile})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_EQ(io::readFile(dir / io::kPathCsvFile), io::pathCsv(a.geometry, p));
  // A second plan replaces the folder as a whole: no stale file survives
  // (the track of the previous plan, say).
  io::writeFile(dir / "track.csv", "x");
  PlannerSettings s;
  s.delta_j = 2;
  io::writePlan(dir, a, plan(a, s));
  EXPECT_FALSE(fs::exists(dir / "track.csv"));
  EXPECT_EQ(nlohmann::json::parse(io::readFile(dir / io::kPlanJsonFile))["delta_j"], 2);
  std::size_t entries = 0;
  for (const auto& e : fs::directory_iterator(dir.parent_path())) entries += e.path().filename().string().find(".tmp") != std::string::npos;
  EXPECT_EQ(entries, 0u) << "temporary folders left behind";
}

TEST(WritePlan, RefusesAFolderHoldingSomethingElse) {
  const GridAssets a = exportAssets();
  const fs::path dir = scratch("foreign");
  fs::create_directories(dir);
  io::writeFile(dir / "notes.txt", "the user's");
  EXPECT_THROW(io::writePlan(dir, a, exportPlan(a)), InputError);
  EXPECT_EQ(io::readFile(dir / "notes.txt"), "the user's");
  EXPECT_FALSE(fs::exists(dir / io::kPathCsvFile));
}

TEST(WritePlan, IdenticalInputsGiveIdenticalBytes) {
  const GridAssets a = exportAssets();
  const fs::path d1 = scratch("same1"), d2 = scratch("same2");
  io::writePlan(d1, a, exportPlan(a));
  io::writePlan(d2, a, exportPlan(a));
  for (const char* f : {io::kPathCsvFile, io::kPlanJsonFile, io::kPlanPngFile, io::kPathPlyFile})
    EXPECT_EQ(io::readFile(d1 / f), io::readFile(d2 / f)) << f;
  // With the timings asked for, only plan.json may differ.
  const fs::path d3 = scratch("timed");
  io::PlanOutputOptions timed;
  timed.timings = true;
  io::writePlan(d3, a, exportPlan(a), timed);
  EXPECT_TRUE(nlohmann::json::parse(io::readFile(d3 / io::kPlanJsonFile)).contains("timings_ms"));
  EXPECT_EQ(io::readFile(d1 / io::kPathPlyFile), io::readFile(d3 / io::kPathPlyFile));
}

TEST(WritePlan, UnwritableFolderIsAnInputError) {
  const GridAssets a = exportAssets();
  const fs::path blocker = scratch("blocker");
  io::writeFile(blocker, "a file where a folder's parent should be");
  EXPECT_THROW(io::writePlan(blocker / "plan", a, exportPlan(a)), InputError);
}
