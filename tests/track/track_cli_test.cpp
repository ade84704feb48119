// `climbcover track` as a user meets it: a demo plan tracked to completion,
// the files in the plan folder, and bad input refused with exit 2 and one
// line naming the file or option.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../support/cli_shell.hpp"
#include "../support/demo_fixture.hpp"

namespace fs = std::filesystem;

namespace {
using namespace climbcover::test;  // run, slurp, lines: tests/support/cli_shell.hpp
using Result = ShellResult;

fs::path demoDir() {
  return fs::path(CLIMBCOVER_BINARY_DIR) / "test_track_tmp" / ("demo-" + std::to_string(::getpid()));
}

// A writable copy of the demo's assets and default plan (track writes into
// the plan folder), from the demo made once per ctest run
// (tests/support/demo_fixture.hpp), once per test process, removed at exit.
const fs::path& demo() {
  static const fs::path dir = [] {
    const fs::path d = demoDir();
    copyFixture(demoFixture() / "assets", d / "assets");
    copyFixture(demoFixture() / "plan", d / "plan");
    std::atexit([] {
      std::error_code ec;
      fs::remove_all(demoDir(), ec);
    });
    return d;
  }();
  return dir;
}
}  // namespace

TEST(TrackCli, DemoPlanIsTrackedToTheIssuesBar) {
  const fs::path plan = demo() / "plan";
  ASSERT_TRUE(fs::is_regular_file(plan / "poses.csv"));
  const Result r = run("track " + plan.string() + " --every 50");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, (plan / "track.csv").string() + "\n");
  const std::string csv = slurp(plan / "track.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "time_s,theta,axial,psi,x,y,z,qx,qy,qz,qw,waypoint");
  const auto j = nlohmann::json::parse(slurp(plan / "track.json"));
  EXPECT_EQ(j["completed"], true);
  EXPECT_EQ(j["seam_crossings"], 0);
  EXPECT_LT(j["deviation_m"]["max"].get<double>(), j["sensor_width_m"].get<double>() / 2);
  EXPECT_GE(j["coverage"]["swept_share"].get<double>(), 0.99);
  // Again: the same bytes.
  ASSERT_EQ(run("track -q " + plan.string() + " --every 50").status, 0);
  EXPECT_EQ(slurp(plan / "track.csv"), csv);
  // -o writes elsewhere and leaves the plan folder's files alone.
  const fs::path other = demo() / "elsewhere";
  ASSERT_EQ(run("track -q " + plan.string() + " --every 50 -o " + other.string()).status, 0);
  EXPECT_EQ(slurp(other / "track.csv"), csv);
}

TEST(TrackCli, BadInputExitsTwoNamingTheFileOrOption) {
  const fs::path base = demo();
  const fs::path missing = base / "no-such-plan";
  const std::string plan = (base / "plan").string();
  const std::pair<std::string, std::string> cases[] = {
      {"track " + missing.string(), "no-such-plan"},
      {"track " + (base / "assets").string(), "plan.json"},  // an assets folder, not a plan
      {"track " + plan + " --assets " + missing.string(), "no-such-plan"},
      {"track " + plan + " --gain -1", "--gain"},
      {"track " + plan + " --gain 50", "--gain"},  // K dt = 2.5
      {"track " + plan + " --dt 0", "--dt"},
      {"track " + plan + " --formula sideways", "--formula"},
      {"track " + plan + " --max-steps 100", "--max-steps"},
      {"track " + plan + " --sensor-width -2", "--sensor-width"},
  };
  for (const auto& [args, needle] : cases) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.err;
    EXPECT_EQ(lines(r.err), 1u) << args << ": " << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << ": " << r.err;
  }
  // A broken plan.json names itself.
  const fs::path broken = base / "broken";
  fs::create_directories(broken);
  std::ofstream(broken / "plan.json") << "{ not json";
  const Result r = run("track " + broken.string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("plan.json"), std::string::npos) << r.err;
}
