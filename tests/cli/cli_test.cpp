// The command line as a user meets it: exit codes and one-line messages.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/cli_shell.hpp"

namespace fs = std::filesystem;

namespace {
using namespace climbcover::test;  // run, slurp, lines: tests/support/cli_shell.hpp
using Result = ShellResult;

const std::string kData = std::string(CLIMBCOVER_SOURCE_DIR) + "/data/example/";
}  // namespace

TEST(Cli, HelpAndVersionSucceed) {
  EXPECT_EQ(run("--help").status, 0);
  const Result v = run("--version");
  EXPECT_EQ(v.status, 0);
  EXPECT_NE(v.out.find("climbcover"), std::string::npos);
  for (const char* sub : {"inspect", "prepare", "plan", "info", "densify", "demo"}) {
    const Result h = run(std::string(sub) + " --help");
    EXPECT_EQ(h.status, 0) << sub;
    EXPECT_NE(h.out.find(sub), std::string::npos) << sub;
  }
}

TEST(Cli, UsageErrorsExitTwoWithOneLine) {
  for (const char* args : {"", "frobnicate", "inspect", "inspect --bogus x.obj", "plan", "prepare x.obj"}) {
    const Result r = run(args);
    EXPECT_EQ(r.status, 2) << "'" << args << "'";
    EXPECT_EQ(lines(r.err), 1u) << "'" << args << "': " << r.err;
  }
}

TEST(Cli, BadInputNamesTheFile) {
  const fs::path dir = fs::temp_directory_path() / ("climbcover_cli_in_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "garbage.obj") << "this is not a mesh\x01\x02";
  std::ofstream(dir / "bad.yaml") << "parts:\n  - {match: '(', label: wing}\n";
  const std::string cases[][2] = {
      {"inspect " + (dir / "missing.obj").string(), "missing.obj"},
      {"inspect " + (dir / "garbage.obj").string(), "garbage.obj"},
      {"inspect " + kData + "aircraft.obj --rules " + (dir / "bad.yaml").string(), "bad.yaml"},
      {"info " + (dir / "no-such-assets").string(), "no-such-assets"},
      {"plan " + (dir / "no-such-assets").string() + " -o " + (dir / "p").string(), "no-such-assets"},
      {"prepare " + kData + "aircraft.obj --rules " + kData + "rules.yaml --dz -1 -o " + (dir / "a").string(), "--dz"},
  };
  for (const auto& c : cases) {
    const Result r = run(c[0]);
    EXPECT_EQ(r.status, 2) << c[0] << "\n" << r.err;
    EXPECT_EQ(lines(r.err), 1u) << c[0] << "\n" << r.err;
    EXPECT_NE(r.err.find(c[1]), std::string::npos) << c[0] << "\n" << r.err;
  }
  EXPECT_FALSE(fs::exists(dir / "a"));  // a refused prepare writes nothing
}

TEST(Cli, InspectListsTheExampleParts) {
  const Result r = run("inspect " + kData + "aircraft.obj --rules " + kData + "rules.yaml");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* part : {"fuselage", "nose_radome", "wing_left", "engine_right", "door_left_1", "vertical_stabilizer"})
    EXPECT_NE(r.out.find(part), std::string::npos) << part;
  EXPECT_NE(r.out.find("(dropped)"), std::string::npos);  // the beacons
}

TEST(Cli, PrepareThenPlanThenInfo) {
  const fs::path dir = fs::temp_directory_path() / ("climbcover_cli_e2e_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const Result p = run("prepare " + kData + "aircraft.obj --rules " + kData + "rules.yaml -q -o " + (dir / "assets").string());
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_TRUE(p.err.empty()) << "--quiet printed: " << p.err;
  for (const char* f : {"grid.json", "labels.png", "radius.tiff", "normals.tiff", "cloud.pcd"})
    EXPECT_TRUE(fs::is_regular_file(dir / "assets" / f)) << f;
  const Result i = run("info " + (dir / "assets").string());
  ASSERT_EQ(i.status, 0) << i.err;
  EXPECT_NE(i.out.find("fuselage"), std::string::npos);
  const Result pl = run("plan " + (dir / "assets").string() + " -q -o " + (dir / "plan").string());
  ASSERT_EQ(pl.status, 0) << pl.err;
  for (const char* f : {"path.csv", "plan.json", "plan.png", "path.ply"})
    EXPECT_TRUE(fs::is_regular_file(dir / "plan" / f)) << f;
}
