// `climbcover coverage` as a user meets it: a coarse plan of the bundled
// example measured on its mesh and on the grid, deterministic bytes, and bad
// input refused with exit 2 and one line naming the file or option, leaving
// earlier results untouched.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/cli_shell.hpp"

namespace fs = std::filesystem;

namespace {
using namespace climbcover::test;
using Result = ShellResult;

fs::path tmpDir() { return fs::path(CLIMBCOVER_BINARY_DIR) / "test_coverage_tmp" / ("p" + std::to_string(::getpid())); }

// A coarse grid (7.2 deg x 0.3 m) and coarse skin samples (10 cm), for CI, of the example, prepared from a copy of
// its mesh (so a test can move it), and its plan; once per process.
const fs::path& fixture() {
  static const fs::path dir = [] {
    const fs::path d = tmpDir();
    const fs::path data = fs::path(CLIMBCOVER_SOURCE_DIR) / "data" / "example";
    fs::remove_all(d);
    fs::create_directories(d);
    fs::copy_file(data / "aircraft.obj", d / "aircraft.obj");
    Result r = run("prepare -q " + (d / "aircraft.obj").string() + " --rules " + (data / "rules.yaml").string() +
                   " --dtheta-deg 7.2 --dz 0.3 -o " + (d / "assets").string());
    EXPECT_EQ(r.status, 0) << r.err;
    r = run("plan -q " + (d / "assets").string() + " -o " + (d / "plan").string());
    EXPECT_EQ(r.status, 0) << r.err;
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(tmpDir(), ec);
    });
    return d;
  }();
  return dir;
}

void expectRefused(const Result& r, const std::string& names) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(names), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace

TEST(CoverageCli, MeasuresOnTheMeshAndTheGridDeterministically) {
  const fs::path plan = fixture() / "plan";
  const fs::path out1 = fixture() / "c1", out2 = fixture() / "c2", grid = fixture() / "cg";
  Result r = run("coverage -q --spacing 0.1 " + plan.string() + " -o " + out1.string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("coverage -q --spacing 0.1 " + plan.string() + " -o " + out2.string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(slurp(out1 / "coverage.json"), slurp(out2 / "coverage.json"));
  EXPECT_EQ(slurp(out1 / "coverage.png"), slurp(out2 / "coverage.png"));
  EXPECT_TRUE(fs::is_regular_file(out1 / "coverage3d.png"));
  const auto j = nlohmann::json::parse(slurp(out1 / "coverage.json"));
  EXPECT_EQ(j["skin"]["source"], "mesh");
  const double skin = j["traversable_skin_m2"].get<double>();
  const auto& on = j["sensor_on"];
  double by = on["unscanned_m2"].get<double>();
  for (const char* k : {"1", "2", "3", "4+"}) by += on["scanned_m2_by_passes"][k].get<double>();
  EXPECT_NEAR(by, skin, 1e-4 * skin);
  EXPECT_LE(on["scanned_m2"].get<double>(), j["sensor_always_on"]["scanned_m2"].get<double>());
  // The default plan scans nearly all of the skin about once (issue 13):
  // 98.2 % and 1.34 passes on this coarse grid (99.9 % and 1.33 at the
  // paper's, docs/spacing.md); the paper's spacing scans it 3.3 times.
  EXPECT_GE(on["scanned_percent"].get<double>(), 97.5);
  EXPECT_LT(on["mean_passes"].get<double>(), 1.5);
  double previous = 1e300;
  for (const auto& p : on["patches"]) {  // largest first
    EXPECT_LE(p["area_m2"].get<double>(), previous);
    previous = p["area_m2"].get<double>();
  }
  r = run("coverage -q --spacing 0.1 --skin grid " + plan.string() + " -o " + grid.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto g = nlohmann::json::parse(slurp(grid / "coverage.json"));
  EXPECT_EQ(g["skin"]["source"], "grid");
  // The mesh and the grid's surface agree on the skin's area within 5 %.
  EXPECT_NEAR(g["traversable_skin_m2"].get<double>(), skin, 0.05 * skin);
}

TEST(CoverageCli, RefusesBadInputAndKeepsEarlierResults) {
  const fs::path plan = fixture() / "plan";
  ASSERT_EQ(run("coverage -q --spacing 0.1 " + plan.string()).status, 0);
  const std::string before = slurp(plan / "coverage.json");
  // A sensor of no width, or wider than the aircraft.
  expectRefused(run("coverage -q --spacing 0.1 " + plan.string() + " --sensor-width 0"), "--sensor-width");
  expectRefused(run("coverage -q --spacing 0.1 " + plan.string() + " --sensor-width 500"), "--sensor-width");
  // --track without a track.
  expectRefused(run("coverage -q --spacing 0.1 --track " + plan.string()), "track.csv");
  // A mesh that is not the one the assets were prepared from.
  const fs::path other = fixture() / "other.obj";
  fs::copy_file(fs::path(CLIMBCOVER_SOURCE_DIR) / "data" / "example" / "aircraft.obj", other,
                fs::copy_options::overwrite_existing);
  { std::ofstream(other, std::ios::app) << "# edited\n"; }
  expectRefused(run("coverage -q --spacing 0.1 " + plan.string() + " --mesh " + other.string()), other.string());
  // The mesh grid.json names has moved.
  fs::rename(fixture() / "aircraft.obj", fixture() / "moved.obj");
  const Result moved = run("coverage -q --spacing 0.1 " + plan.string());
  fs::rename(fixture() / "moved.obj", fixture() / "aircraft.obj");
  expectRefused(moved, "aircraft.obj");
  // The plan's assets moved (plan.json's relative path no longer leads to them).
  expectRefused(run("coverage -q --spacing 0.1 " + plan.string() + " --assets " + (fixture() / "nowhere").string()), "grid.json");
  EXPECT_EQ(slurp(plan / "coverage.json"), before);
}

// The simulated robot drives the same runs as the plan, border passes
// included, so the sensor switches on for as many sweeps from track.csv as
// from the plan's waypoints (the track once scanned on inspect legs only).
TEST(CoverageCli, TrackScansTheSameRunsAsThePlanBorderPassesIncluded) {
  const fs::path plan = fixture() / "plan-tracked";  // a copy: the fixture's plan must keep no track.csv
  fs::remove_all(plan);
  fs::copy(fixture() / "plan", plan);
  ASSERT_NE(slurp(plan / "path.csv").find("\nborder,"), std::string::npos) << "the fixture plan has no border pass";
  Result r = run("track -q " + plan.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const fs::path from_plan = fixture() / "c-plan", from_track = fixture() / "c-track";
  r = run("coverage -q --spacing 0.1 " + plan.string() + " -o " + from_plan.string());
  ASSERT_EQ(r.status, 0) << r.err;
  r = run("coverage -q --spacing 0.1 --track " + plan.string() + " -o " + from_track.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto p = nlohmann::json::parse(slurp(from_plan / "coverage.json"));
  const auto t = nlohmann::json::parse(slurp(from_track / "coverage.json"));
  // One sweep per run (its turns included) on both. The plan turns in place
  // at every waypoint, the track only where the turn exceeds its heading
  // threshold, so a one-cell run the path crosses nearly straight is a
  // sweep (scanning a sliver) in the plan alone: 233 against 228 here. The
  // inspect-only rule this guards against gave 171 against 207.
  const double ps = p["sensor_on"]["sweeps"].get<double>(), ts = t["sensor_on"]["sweeps"].get<double>();
  EXPECT_NEAR(ts, ps, 0.04 * ps);
  EXPECT_GT(t["sensor_on"]["scanned_percent"].get<double>(), p["sensor_on"]["scanned_percent"].get<double>() - 2);
}
