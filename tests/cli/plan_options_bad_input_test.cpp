// PlannerSettings as a user meets them through `climbcover plan` (issue 7,
// plan options): a sensor width of zero, negative or wider than the grid, a
// start cell outside the grid or on an obstacle, and a grid without a free
// cell give exit 2, one line naming the option (or the folder), and no plan.
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bad_input.hpp"

namespace fs = std::filesystem;
using namespace climbcover::clitest;

namespace {

// A cylinder's assets (dz 0.5 m) with a hatch painted on a block of cells.
struct HatchedAssets {
  Scratch s;
  fs::path assets = s / "cyl-assets", plan = s / "plan";
  int rows = 0, cols = 0;
  struct {
    int i = 0, j = 0;
  } hatch;  // the centre of the painted hatch
  HatchedAssets() {
    const fs::path mesh = s.file("cyl.obj", cylinderObj("fuselage"));
    const CliResult r = runCli({"prepare", mesh.string(), "--dz", "0.25", "-q", "-o", assets.string()}, s / "c");
    EXPECT_EQ(r.status, 0) << r.err;
    const nlohmann::json g = nlohmann::json::parse(slurp(assets / "grid.json"));
    rows = g["i_max"];
    cols = g["j_max"];
    paint(cv::Rect(cols / 2 - 1, rows / 2 - 1, 3, 3));
    hatch.i = rows / 2;
    hatch.j = cols / 2;
  }
  // Paints the cells of `r` (columns x rows) as hatch, through the label editor.
  void paint(const cv::Rect& r) const {
    const fs::path image = s / "edit.png";
    ASSERT_EQ(runCli({"labels", "export", assets.string(), "-o", image.string()}, s / "c").status, 0);
    cv::Mat m = cv::imread(image.string(), cv::IMREAD_UNCHANGED);
    m(r & cv::Rect(0, 0, m.cols, m.rows)).setTo(cv::Scalar(0, 255, 0));  // hatch, RGB (0, 255, 0)
    ASSERT_TRUE(cv::imwrite(image.string(), m));
    const CliResult imp = runCli({"labels", "import", assets.string(), image.string()}, s / "c");
    ASSERT_EQ(imp.status, 0) << imp.err;
  }
  std::vector<std::string> planArgs(std::vector<std::string> extra) const {
    std::vector<std::string> a{"plan", assets.string(), "-q", "-o", plan.string()};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }
};

}  // namespace

TEST(PlanOptionsBadInput, TheFixturePlans) {
  HatchedAssets h;
  const CliResult r = runCli(h.planArgs({"--start", std::to_string(h.hatch.i) + ",0"}), h.s / "c");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::exists(h.plan / "plan.json"));
}

TEST(PlanOptionsBadInput, SensorWidthZeroNegativeOrWiderThanTheGrid) {
  HatchedAssets h;
  expectRefused(h.s, h.planArgs({"--sensor-width", "0"}), {"--sensor-width 0", "positive length"});
  expectRefused(h.s, h.planArgs({"--sensor-width", "-1"}), {"--sensor-width -1", "positive length"});
  expectRefused(h.s, h.planArgs({"--sensor-width", "nan"}), {"--sensor-width"});
  expectRefused(h.s, h.planArgs({"--spacing", "paper", "--sensor-width", "0.1"}), {"--sensor-width 0.1", "delta_j", "= 0 cells"});
  expectRefused(h.s, h.planArgs({"--spacing", "paper", "--sensor-width", "1000"}), {"--sensor-width 1000", "wider than the grid"});
  expectRefused(h.s, h.planArgs({"--delta-j", "0"}), {"--delta-j 0", "at least 1"});
  expectRefused(h.s, h.planArgs({"--delta-j", "-3"}), {"--delta-j"});
  expectRefused(h.s, h.planArgs({"--delta-j", std::to_string(h.cols)}), {"wider than the grid"});
  EXPECT_FALSE(fs::exists(h.plan));
}

TEST(PlanOptionsBadInput, StartOutsideTheGridOrOnAnObstacle) {
  HatchedAssets h;
  const std::string on = std::to_string(h.hatch.i) + "," + std::to_string(h.hatch.j);
  expectRefused(h.s, h.planArgs({"--start", on}), {"--start " + on});
  for (const std::string& out : std::vector<std::string>{std::to_string(h.rows) + ",0", "-1,0", "0," + std::to_string(h.cols), "5,-2"})
    expectRefused(h.s, h.planArgs({"--start", out}), {"--start", "outside the grid"});
  for (const char* bad : {"1", "1,2,3", "a,b", "1.5,2"}) expectRefused(h.s, h.planArgs({"--start", bad}), {"--start"});
  EXPECT_FALSE(fs::exists(h.plan));
}

TEST(PlanOptionsBadInput, NoFreeCell) {
  HatchedAssets h;
  h.paint(cv::Rect(0, 0, h.cols, h.rows));  // every cell a hatch
  expectRefused(h.s, h.planArgs({}), {h.assets.string(), "no free cell"});
  EXPECT_FALSE(fs::exists(h.plan));
}
