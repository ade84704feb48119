// `climbcover export` checked by real clients: the bag read back by
// Debian's python3-rosbag, the glb rendered off-screen by f3d, and bad
// input refused with exit 2, one line, nothing written. A small plan
// (48 x 40 cells) with its simulated track keeps this cheap.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../support/cli_shell.hpp"
#include "climbcover/export/write_plan.hpp"
#include "climbcover/io/assets_io.hpp"
#include "export_fixture.hpp"

namespace fs = std::filesystem;

namespace climbcover {
namespace {
using namespace climbcover::testing;
using climbcover::test::run;
using climbcover::test::slurp;

fs::path base() { return fs::path(CLIMBCOVER_BINARY_DIR) / "test_export_tmp" / std::to_string(::getpid()); }

// assets/ and plan/ (with track.csv) of the export fixture, once per process.
const fs::path& planDir() {
  static const fs::path dir = [] {
    fs::remove_all(base());
    io::AssetsFile assets;
    assets.grid = exportAssets();
    io::writeAssets(base() / "assets", assets);
    io::PlanOutputOptions o;
    o.assets_dir = base() / "assets";
    io::writePlan(base() / "plan", assets.grid, exportPlan(assets.grid), o);
    const auto r = run("track -q " + (base() / "plan").string());
    EXPECT_EQ(r.status, 0) << r.err;
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(base(), ec);
    });
    return base() / "plan";
  }();
  return dir;
}

std::vector<std::vector<double>> csvRows(const fs::path& file, std::size_t first, std::size_t count) {
  std::vector<std::vector<double>> rows;
  const auto lines = splitLines(slurp(file));
  for (std::size_t n = 1; n < lines.size(); ++n) {
    const auto f = splitFields(lines[n], ',');
    std::vector<double> row;
    for (std::size_t k = first; k < first + count; ++k) row.push_back(std::stod(f.at(k)));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json readBag(const fs::path& bag) {
  const fs::path out = base() / "bag.json";
  const std::string cmd = "/usr/bin/python3 " + std::string(CLIMBCOVER_SOURCE_DIR) + "/tests/export/read_bag.py " +
                          bag.string() + " > " + out.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  return nlohmann::json::parse(slurp(out));
}

TEST(ExportCli, BagReadsBackWithRosbagPoseForPose) {
  const fs::path plan = planDir(), bag = base() / "plan.bag";
  const auto r = run("export -q " + plan.string() + " --ros " + bag.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, bag.string() + "\n");
  const nlohmann::json j = readBag(bag);

  const auto poses = csvRows(plan / "poses.csv", 4, 7);   // x y z qx qy qz qw
  const auto track = csvRows(plan / "track.csv", 4, 7);
  const auto times = csvRows(plan / "track.csv", 0, 1);
  ASSERT_GT(track.size(), 1u);
  const std::map<std::string, std::pair<std::string, std::size_t>> want = {
      {"/climbcover/path", {"nav_msgs/Path", 1}},
      {"/climbcover/segments", {"visualization_msgs/MarkerArray", 1}},
      {"/climbcover/skin", {"visualization_msgs/Marker", 1}},
      {"/climbcover/track", {"geometry_msgs/PoseStamped", track.size()}}};
  ASSERT_EQ(j["topics"].size(), want.size()) << j["topics"].dump();
  for (const auto& [topic, tc] : want) {
    EXPECT_EQ(j["topics"][topic]["type"], tc.first) << topic;
    EXPECT_EQ(j["topics"][topic]["count"], tc.second) << topic;
  }
  // Every pose of the path, equal to poses.csv (6 and 9 decimals) within 1e-6.
  EXPECT_EQ(j["path_frame"], "aircraft");
  EXPECT_EQ(j["path_pose_frames"], nlohmann::json::array({"aircraft"}));
  ASSERT_EQ(j["path"].size(), poses.size());
  double worst = 0;
  for (std::size_t n = 0; n < poses.size(); ++n)
    for (std::size_t k = 0; k < 7; ++k) worst = std::max(worst, std::abs(j["path"][n][k].get<double>() - poses[n][k]));
  EXPECT_LE(worst, 1e-6);
  // The track at its simulated times after the bag's start, first and last as in track.csv.
  for (const auto& [key, row] : {std::pair{"track_first", std::size_t(0)}, std::pair{"track_last", track.size() - 1}}) {
    const auto& t = j[key];
    EXPECT_NEAR(t[0].get<double>(), 1.0 + times[row][0], 1e-6) << key;  // bag time
    EXPECT_NEAR(t[1].get<double>(), 1.0 + times[row][0], 1e-6) << key;  // header stamp
    for (std::size_t k = 0; k < 7; ++k) EXPECT_NEAR(t[2 + k].get<double>(), track[row][k], 1e-6) << key << k;
  }
  // Markers: line strips per kind, a sphere at each end.
  std::map<std::string, int> kinds;
  for (const auto& m : j["segments"]) {
    EXPECT_EQ(m["frame"], "aircraft");
    const std::string ns = m["ns"];
    kinds[ns] += 1;
    EXPECT_EQ(m["type"], ns == "start" || ns == "end" ? 2 : 4) << ns;  // SPHERE, LINE_STRIP
    if (m["type"] == 4) {
      EXPECT_GE(m["points"], 2);
    }
  }
  EXPECT_EQ(kinds["start"], 1);
  EXPECT_EQ(kinds["end"], 1);
  EXPECT_GT(kinds["inspect"], 1);
  EXPECT_GT(kinds["connect"], 0);
  // The skin: two triangles per cell (every cell of the fixture has a surface), a colour per vertex.
  const GridGeometry g = exportAssets().geometry;
  EXPECT_EQ(j["skin"]["type"], 11);  // TRIANGLE_LIST
  EXPECT_EQ(j["skin"]["points"], 6 * g.cells());
  EXPECT_EQ(j["skin"]["colors"], 6 * g.cells());

  // The same plan gives the same bytes.
  const std::string bytes = slurp(bag);
  ASSERT_EQ(run("export -q " + plan.string() + " --ros " + bag.string()).status, 0);
  EXPECT_EQ(slurp(bag), bytes);
}

bool xvfbStarts() { return std::system("xvfb-run -a true >/dev/null 2>&1") == 0; }

TEST(ExportCli, F3dRendersTheGlbToAPictureThatIsNotBlank) {
  const fs::path plan = planDir(), glb = base() / "plan.glb", png = base() / "f3d.png";
  const auto r = run("export -q " + plan.string() + " --gltf " + glb.string());
  ASSERT_EQ(r.status, 0) << r.err;
  if (!xvfbStarts()) GTEST_SKIP() << "xvfb-run cannot start an X server here";
  const std::string cmd = "xvfb-run -a f3d --dry-run --resolution=400,300 --bg-color=1,1,1 --camera-azimuth-angle=60 --camera-elevation-angle=35 --output=" + png.string() +
                          " " + glb.string() + " >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  const cv::Mat img = cv::imread(png.string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  EXPECT_EQ(img.cols, 400);
  std::size_t drawn = 0, reddish = 0;
  for (int y = 0; y < img.rows; ++y)
    for (int x = 0; x < img.cols; ++x) {
      const cv::Vec3b p = img.at<cv::Vec3b>(y, x);  // BGR
      drawn += p != cv::Vec3b(255, 255, 255);
      reddish += p[2] > 120 && p[2] > 2 * p[1] && p[2] > 2 * p[0];  // the inspection lines
    }
  EXPECT_GT(drawn, img.total() / 20) << "the aircraft should fill a good part of the picture";
  EXPECT_GT(reddish, 50u) << "the inspection path should show";
}

TEST(ExportCli, CoverageResultAddsTheUnscannedPatches) {
  const fs::path plan = planDir(), bag = base() / "c.bag", glb = base() / "c.glb";
  // A result in the shape `climbcover coverage` writes: two patches.
  io::writeFileAtomic(plan / "coverage.json", R"({"format": "climbcover-coverage", "version": 1, "sensor_on": {
      "unscanned_patches": 2, "patches": [
        {"area_m2": 0.3, "theta": -2.6, "axial": 1.0, "cell": [3, 4], "nearest_obstacle": "window"},
        {"area_m2": 0.1, "theta": 0.8, "axial": 7.3, "cell": [30, 30], "nearest_obstacle": "hatch"}]}})");
  const auto r = run("export -q " + plan.string() + " --ros " + bag.string() + " --gltf " + glb.string());
  fs::remove(plan / "coverage.json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = readBag(bag);
  EXPECT_EQ(j["topics"]["/climbcover/unscanned"]["type"], "visualization_msgs/Marker");
  EXPECT_EQ(j["unscanned"]["points"], 2 * 24 * 3);  // two discs of 24 triangles
  const std::string b = slurp(glb);
  EXPECT_NE(b.find("\"unscanned\""), std::string::npos);
}

TEST(ExportCli, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const fs::path plan = planDir(), out = base() / "bad";
  fs::create_directories(out);
  fs::create_directories(base() / "empty");
  const std::string glb = (out / "x.glb").string(), bag = (out / "x.bag").string();
  const std::pair<std::string, std::string> cases[] = {
      {"export " + (base() / "assets").string() + " --gltf " + glb, "plan.json"},  // assets, not a plan
      {"export " + (base() / "empty").string() + " --ros " + bag, "plan.json"},
      {"export " + (base() / "missing").string() + " --ros " + bag, "missing"},
      {"export " + plan.string() + " --gltf " + (base() / "no-such-dir" / "x.glb").string(), "no-such-dir"},
      {"export " + plan.string() + " --ros " + (base() / "no-such-dir" / "x.bag").string(), "no-such-dir"},
      {"export " + plan.string(), "--ros"},
      {"export " + plan.string() + " --gltf " + (out / "x.gltf").string(), ".glb"},
      {"export " + plan.string() + " --ros " + (out / "x.txt").string(), ".bag"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = run(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << args << "\n" << r.err;
  }
  EXPECT_TRUE(fs::is_empty(out));
  EXPECT_FALSE(fs::exists(base() / "no-such-dir"));
  // A broken coverage result is named, and an earlier export is left as it was.
  ASSERT_EQ(run("export -q " + plan.string() + " --gltf " + glb).status, 0);
  const std::string before = slurp(glb);
  io::writeFileAtomic(plan / "coverage.json", R"({"format": "climbcover-coverage", "sensor_on": {"patches": [
      {"area_m2": 1, "theta": 0, "axial": 0, "cell": [99, 0]}]}})");
  const auto r = run("export " + plan.string() + " --gltf " + glb);
  fs::remove(plan / "coverage.json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("coverage.json"), std::string::npos) << r.err;
  EXPECT_EQ(slurp(glb), before);
  EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1);
}

}  // namespace
}  // namespace climbcover
