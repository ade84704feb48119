// `climbcover render` as a user meets it, on the demo's own outputs.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <string>

#include "../support/cli_shell.hpp"
#include "../support/demo_fixture.hpp"

namespace fs = std::filesystem;

namespace {
using namespace climbcover::test;  // run, slurp, lines: tests/support/cli_shell.hpp
using Result = ShellResult;

const fs::path& scratch() {
  static const fs::path dir = fs::temp_directory_path() / ("climbcover_render_cli_" + std::to_string(::getpid()));
  return dir;
}

// The demo's folder, made once per ctest run (tests/support/demo_fixture.hpp)
// and only read here: a test that changes a file works on a copy.
class RenderCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    demo_ = demoFixture();
    fs::create_directories(scratch());
  }
  static void TearDownTestSuite() { fs::remove_all(scratch()); }
  static fs::path demo_;
};
fs::path RenderCli::demo_;

void expectPngs(const fs::path& dir, const std::vector<std::string>& names) {
  std::vector<std::string> found;
  for (const auto& e : fs::directory_iterator(dir)) found.push_back(e.path().filename().string());
  std::sort(found.begin(), found.end());
  std::vector<std::string> expected;
  for (const std::string& n : names) expected.push_back(n + ".png");
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(found, expected) << dir;
  for (const std::string& n : expected) {
    const cv::Mat img = cv::imread((dir / n).string(), cv::IMREAD_UNCHANGED);
    EXPECT_GE(img.cols, 1200) << n;
  }
}
}  // namespace

TEST_F(RenderCli, DemoRendersEverythingItMade) {
  expectPngs(demo_ / "render", {"radius", "labels", "areas", "normals", "normals3d", "view3d", "plan", "plan-none",
                                "coverage", "coverage3d"});
}

TEST_F(RenderCli, AssetsFolderGivesTheGridFigures) {
  const fs::path out = scratch() / "r-assets";
  const Result r = run("render " + (demo_ / "assets").string() + " -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  expectPngs(out, {"radius", "labels", "areas", "normals", "normals3d", "view3d"});
  EXPECT_EQ(lines(r.out), 6u) << r.out;  // one line per file
  EXPECT_NE(r.out.find((out / "labels.png").string()), std::string::npos);
}

TEST_F(RenderCli, WithoutCloudPcdTheViewUsesTheGridPoints) {
  const fs::path assets = scratch() / "no-cloud";
  fs::create_directories(assets);
  for (const char* f : {"grid.json", "labels.png", "radius.tiff", "normals.tiff"}) fs::copy(demo_ / "assets" / f, assets / f);
  const fs::path out = scratch() / "r-no-cloud";
  const Result r = run("render " + assets.string() + " --only view3d -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  expectPngs(out, {"view3d"});
  const Result with_cloud = run("render " + (demo_ / "assets").string() + " --only view3d -o " + (out.string() + "-c"));
  ASSERT_EQ(with_cloud.status, 0) << with_cloud.err;
  EXPECT_FALSE(slurp(out / "view3d.png") == slurp(out.string() + "-c/view3d.png"));
}

TEST_F(RenderCli, PlanFolderMatchesWhatDemoRenderedByteForByte) {
  const fs::path out = scratch() / "r-plan";
  const Result r = run("render " + (demo_ / "plan").string() + "/ -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const std::vector<std::string> all = {"radius", "labels", "areas", "normals", "normals3d", "view3d", "plan", "plan-none",
                                         "coverage", "coverage3d"};
  expectPngs(out, all);
  for (const std::string& n : all)
    EXPECT_TRUE(slurp(out / (n + ".png")) == slurp(demo_ / "render" / (n + ".png"))) << n;
}

TEST_F(RenderCli, TrackCsvInThePlanFolderAddsTrackPng) {
  // A copy of the plan with a track along row 50, moved with its assets.
  const fs::path copy = scratch() / "moved";
  fs::create_directories(copy);
  fs::copy(demo_ / "plan", copy / "plan");
  {
    std::ofstream t(copy / "plan" / "track.csv");
    t << "time_s,theta,axial,psi,x,y,z,qx,qy,qz,qw,waypoint\n";
    for (int n = 0; n < 200; ++n) t << n * 0.05 << ",0.3," << -20 + 0.1 * n << ",0,0,0,0,0,0,0,1," << n << "\n";
  }
  const fs::path out = scratch() / "r-track";
  const Result r = run("render " + (copy / "plan").string() + " --assets " + (demo_ / "assets").string() +
                       " --only plan,track -o " + out.string());
  ASSERT_EQ(r.status, 0) << r.err;
  expectPngs(out, {"plan", "track"});
  EXPECT_FALSE(slurp(out / "track.png") == slurp(out / "plan.png"));
}

TEST_F(RenderCli, RefusesAnOutputFolderThatHoldsItsInput) {
  for (const fs::path& target : {demo_ / "plan", demo_, demo_ / "assets"}) {
    const Result r = run("render " + (demo_ / "plan").string() + " -o " + target.string() + "/");
    EXPECT_EQ(r.status, 2) << target << ": " << r.err;
    EXPECT_NE(r.err.find("would replace"), std::string::npos) << r.err;
  }
  EXPECT_TRUE(fs::exists(demo_ / "plan" / "plan.json"));
  EXPECT_TRUE(fs::exists(demo_ / "assets" / "grid.json"));
}

TEST_F(RenderCli, BadInputExitsTwoNamingTheFileAndKeepsTheOutput) {
  const fs::path out = scratch() / "keep";
  fs::create_directories(out);
  std::ofstream(out / "radius.png") << "previous render";
  const fs::path broken = scratch() / "broken-plan";
  fs::create_directories(broken);
  fs::copy(demo_ / "plan", broken, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  std::ofstream(broken / "track.csv") << "time,theta\n1,2\n";
  const fs::path empty = scratch() / "empty";
  fs::create_directories(empty);
  const std::pair<std::string, std::string> cases[] = {
      {"render " + (scratch() / "missing").string(), "missing"},
      {"render " + empty.string(), "empty: is neither a plan folder"},
      {"render " + broken.string() + " --assets " + (demo_ / "assets").string(), "track.csv: line 1"},
      {"render " + (demo_ / "assets").string() + " --only plan", "--only"},
      {"render " + (demo_ / "assets").string() + " --delta-j 0", "--delta-j"},
      {"render " + (demo_ / "plan").string() + " --delta-j 2", "--delta-j"},
  };
  for (const auto& [args, needle] : cases) {
    SCOPED_TRACE(args);
    const Result r = run(args + " -o " + out.string());
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
    EXPECT_EQ(slurp(out / "radius.png"), "previous render") << args;
    EXPECT_EQ(std::distance(fs::directory_iterator(out), fs::directory_iterator()), 1) << args;
  }
}

// demo's 3D scene (plan/plan.glb) is the one `export --gltf` makes from the
// plan folder it wrote: the same bytes from the in-memory plan and from the
// files read back.
TEST_F(RenderCli, DemoPlanGlbIsWhatExportWritesByteForByte) {
  ASSERT_TRUE(fs::is_regular_file(demo_ / "plan" / "plan.glb"));
  const fs::path glb = scratch() / "exported.glb";
  const Result r = run("export -q " + (demo_ / "plan").string() + " --gltf " + glb.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(slurp(glb) == slurp(demo_ / "plan" / "plan.glb"));
}

// ctest's `test_render_cli.fixture`: the demo's folder, made anew before every
// test that reads it (MAKES_FIXTURE demo in CMakeLists.txt).
TEST(SharedFixture, Make) { remakeSharedFixture("demo", makeDemo); }
