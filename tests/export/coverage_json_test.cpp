// Reading a coverage result's unscanned patches (coverage.json as
// `climbcover coverage` writes it); a broken file is an InputError naming it.
#include "climbcover/export/coverage_json.hpp"

#include <gtest/gtest.h>

#include "climbcover/core/error.hpp"

namespace climbcover {
namespace {

// The shape of `coverage`'s file, cut to what export reads and a little more.
std::string coverage(const std::string& patches) {
  return R"({"format": "climbcover-coverage", "version": 1, "traversable_skin_m2": 40.5,
             "sensor_on": {"scanned_m2": 39.0, "unscanned_patches": 2, "patches": )" +
         patches + R"(}, "sensor_always_on": {"unscanned_patches": 0}})";
}

TEST(CoverageJson, PatchesWithTheirAreaCentroidAndCell) {
  const GridGeometry g = GridGeometry::ring(10, 8, 0.2);
  const auto p = io::readUnscannedPatches(
      coverage(R"([{"area_m2": 0.5, "theta": 1.25, "axial": 0.3, "cell": [7, 1], "x": 1, "y": 2, "z": 3,
                    "nearest_obstacle": "hatch"},
                   {"area_m2": 0.01, "theta": -3.0, "axial": 1.5, "cell": [0, 7]}])"),
      "coverage.json", g);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_DOUBLE_EQ(p[0].area_m2, 0.5);
  EXPECT_DOUBLE_EQ(p[0].theta, 1.25);
  EXPECT_DOUBLE_EQ(p[0].axial, 0.3);
  EXPECT_EQ(p[0].cell, (CellIndex{7, 1}));
  EXPECT_EQ(p[1].cell, (CellIndex{0, 7}));
  EXPECT_TRUE(io::readUnscannedPatches(coverage("[]"), "c", g).empty());
}

TEST(CoverageJson, BrokenFilesAreNamedWithWhatIsWrong) {
  const GridGeometry g = GridGeometry::ring(10, 8, 0.2);
  const std::string ok = R"("area_m2": 1, "theta": 0, "axial": 0)";
  const std::pair<std::string, const char*> cases[] = {
      {"{", "not valid JSON"},
      {R"({"format": "climbcover-plan"})", "not a coverage result"},
      {R"({"format": "climbcover-coverage"})", "\"patches\""},
      {coverage("3"), "\"patches\""},
      {coverage("[3]"), "not an object"},
      {coverage(R"([{"theta": 0, "axial": 0, "cell": [1, 1]}])"), "\"area_m2\""},
      {coverage(R"([{"area_m2": -1, "theta": 0, "axial": 0, "cell": [1, 1]}])"), "negative"},
      {coverage("[{" + ok + R"(, "cell": [1]}])"), "[i, j]"},
      {coverage("[{" + ok + R"(, "cell": [1.5, 2]}])"), "[i, j]"},
      {coverage("[{" + ok + R"(, "cell": [10, 0]}])"), "outside the 10 x 8 grid"},
      {coverage("[{" + ok + R"(, "cell": [0, -1]}])"), "outside"},
  };
  for (const auto& [text, want] : cases) {
    try {
      io::readUnscannedPatches(text, "plan/coverage.json", g);
      ADD_FAILURE() << text;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("plan/coverage.json"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(want), std::string::npos) << text << " -> " << e.what();
    }
  }
}

}  // namespace
}  // namespace climbcover
