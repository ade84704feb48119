#include "climbcover/export/plan_folder.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "climbcover/core/error.hpp"
#include "climbcover/export/path_csv.hpp"
#include "climbcover/export/write_plan.hpp"
#include "climbcover/io/assets_io.hpp"
#include "climbcover/io/atomic_dir.hpp"
#include "../support/error_of.hpp"
#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;
using climbcover::test::errorOf;
namespace fs = std::filesystem;

namespace {

// A project folder per test holding assets/ and plan/, as `climbcover
// prepare` and `plan` lay them out.
struct Project {
  fs::path root, assets, plan;
  GridAssets grid = exportAssets();
  explicit Project(const std::string& name) {
    root = fs::path(CLIMBCOVER_BINARY_DIR) / "test_export_tmp" / ("folder-" + name);
    fs::remove_all(root);
    fs::create_directories(root);
    assets = root / "assets";
    plan = root / "plan";
    io::AssetsFile f;
    f.grid = grid;
    io::writeAssets(assets, f);
  }
  Plan write(const PlannerSettings& s, bool record_assets = true) {
    const Plan p = climbcover::plan(grid, s);
    io::PlanOutputOptions o;
    if (record_assets) o.assets_dir = assets;
    io::writePlan(plan, grid, p, o);
    return p;
  }
};

void expectSamePath(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.waypoints.size(), b.waypoints.size());
  for (std::size_t n = 0; n < a.waypoints.size(); ++n) {
    EXPECT_EQ(a.waypoints[n].cell, b.waypoints[n].cell) << n;
    EXPECT_EQ(a.waypoints[n].kind, b.waypoints[n].kind) << n;
  }
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.areas.areas.size(), b.areas.areas.size());
}

}  // namespace

TEST(PlanFolder, ReplansExactlyForBothOrdersWithAndWithoutAStart) {
  for (PlanOrder order : {PlanOrder::areas, PlanOrder::none, PlanOrder::optimized}) {
    for (bool given_start : {false, true}) {
      Project pr(std::string(name(order)) + (given_start ? "-start" : ""));
      PlannerSettings s;
      s.order = order;
      s.sensor_width = 0.5;
      if (given_start) s.start = CellIndex{20, 5};
      const Plan written = pr.write(s);
      ASSERT_TRUE(io::isPlanFolder(pr.plan));
      EXPECT_FALSE(io::isPlanFolder(pr.assets));
      const io::PlanFolder f = io::loadPlanFolder(pr.plan);
      EXPECT_EQ(fs::weakly_canonical(f.assets_dir), fs::weakly_canonical(pr.assets));
      EXPECT_EQ(f.settings.order, order);
      EXPECT_EQ(f.settings.sensor_width, 0.5);
      EXPECT_EQ(f.plan.delta_j, written.delta_j);
      EXPECT_EQ(f.plan.start, written.start);
      expectSamePath(f.plan, written);
      EXPECT_EQ(io::pathCsv(f.assets.geometry, f.plan), io::readFile(pr.plan / io::kPathCsvFile));
    }
  }
}

TEST(PlanFolder, RecordsTheAssetsRelativelySoBothFoldersCanMoveTogether) {
  Project pr("moved");
  const Plan written = pr.write({});
  EXPECT_NE(io::readFile(pr.plan / io::kPlanJsonFile).find("\"path\": \"../assets\""), std::string::npos);
  const fs::path moved = pr.root.parent_path() / "folder-moved-elsewhere";
  fs::remove_all(moved);
  fs::rename(pr.root, moved);
  const io::PlanFolder f = io::loadPlanFolder(moved / "plan");
  expectSamePath(f.plan, written);
  fs::remove_all(moved);
}

TEST(PlanFolder, RefusesAssetsThatChangedSinceThePlan) {
  Project pr("changed");
  pr.write({});
  // Another label import would rewrite grid.json's history: any change of
  // grid.json makes the plan stale.
  io::AssetsFile f = io::readAssets(pr.assets);
  f.history.push_back({{"action", "test"}});
  io::writeAssets(pr.assets, f);
  const std::string e = errorOf([&] { io::loadPlanFolder(pr.plan); });
  EXPECT_NE(e.find((pr.assets / "grid.json").string()), std::string::npos) << e;
  EXPECT_NE(e.find("plan again"), std::string::npos) << e;
}

TEST(PlanFolder, RefusesAnEditedPath) {
  Project pr("edited");
  pr.write({});
  std::string csv = io::readFile(pr.plan / io::kPathCsvFile);
  csv.pop_back();
  io::writeFile(pr.plan / io::kPathCsvFile, csv);
  const std::string e = errorOf([&] { io::loadPlanFolder(pr.plan); });
  EXPECT_NE(e.find("path.csv"), std::string::npos) << e;
}

TEST(PlanFolder, WithoutARecordOfTheAssetsAsksForThem) {
  Project pr("unrecorded");
  const Plan written = pr.write({}, false);
  const std::string e = errorOf([&] { io::loadPlanFolder(pr.plan); });
  EXPECT_NE(e.find("--assets"), std::string::npos) << e;
  expectSamePath(io::loadPlanFolder(pr.plan, pr.assets).plan, written);
}

TEST(PlanFolder, NamesTheFileWhenPlanJsonIsMissingOrBroken) {
  Project pr("broken");
  EXPECT_NE(errorOf([&] { io::loadPlanFolder(pr.plan); }).find("plan.json"), std::string::npos);
  pr.write({});
  io::writeFile(pr.plan / io::kPlanJsonFile, "{\"format\": \"climbcover-plan\", \"version\": 1, \"order\": 3}");
  const std::string e = errorOf([&] { io::loadPlanFolder(pr.plan, pr.assets); });
  EXPECT_NE(e.find("plan.json"), std::string::npos) << e;
  EXPECT_NE(e.find("order"), std::string::npos) << e;
  io::writeFile(pr.plan / io::kPlanJsonFile, "not json");
  EXPECT_NE(errorOf([&] { io::loadPlanFolder(pr.plan); }).find("not valid JSON"), std::string::npos);
}
