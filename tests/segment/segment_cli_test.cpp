// `prepare --segment`, `--strict`, `info` and `plan` on a one-piece aircraft
// through the binary: the guard's warning, its exit 2 with nothing lost, and
// the defaults that make the same mesh come out clean.
#include <gtest/gtest.h>

#include "../cli/cli_run.hpp"
#include "../prepare/test_meshes.hpp"

using namespace climbcover::test;
using namespace climbcover::clitest;
namespace fs = std::filesystem;

namespace {
// A barrel with a wing box through it, one part named "body" (the built-in
// rules call it fuselage, as FlightGear's "320_body").
fs::path writeBody(const fs::path& dir) {
  std::vector<ObjPart> parts = {cylinder("c", 2.0, 0.0, 20.0, 48, 40), box("w", {8, -0.45, -10}, {11, -0.15, 10})};
  ObjPart body{"body", {}, {}};
  for (const ObjPart& p : parts) {
    const int base = int(body.v.size());
    body.v.insert(body.v.end(), p.v.begin(), p.v.end());
    for (auto f : p.f) body.f.push_back({f[0] + base, f[1] + base, f[2] + base});
  }
  writeObj(dir / "body.obj", {body});
  return dir / "body.obj";
}
const std::vector<std::string> kCoarse = {"--dtheta-deg", "7.2", "--dz", "0.5"};

std::vector<std::string> args(std::vector<std::string> a) {
  a.insert(a.end(), kCoarse.begin(), kCoarse.end());
  return a;
}
}  // namespace

TEST(SegmentCli, StrictRefusesAWingInTheSkinAndKeepsTheOldAssets) {
  const fs::path d = tempDir("seg-cli-strict");
  const fs::path mesh = writeBody(d), out = d / "assets";
  // Default (auto): clean, no warning.
  const CliResult ok = runCli(args({"prepare", mesh.string(), "-o", out.string()}), d / "c1");
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_EQ(ok.err.find("warning"), std::string::npos) << ok.err;
  const std::string labels = slurp(out / "labels.png");
  // Rules only: the wing is in R; the warning names the file, where, and the remedy.
  const CliResult warn = runCli(args({"prepare", mesh.string(), "--segment", "rules", "-o", (d / "r").string()}), d / "c2");
  ASSERT_EQ(warn.status, 0) << warn.err;
  EXPECT_NE(warn.err.find("warning: " + mesh.string()), std::string::npos) << warn.err;
  EXPECT_NE(warn.err.find("--segment auto"), std::string::npos) << warn.err;
  const CliResult info = runCli({"info", (d / "r").string()}, d / "c3");
  EXPECT_NE(info.out.find("guard:       "), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("jump off the skin"), std::string::npos) << info.out;
  const CliResult plan = runCli({"plan", (d / "r").string(), "-o", (d / "p").string(), "--delta-j", "1", "-q"}, d / "c4");
  EXPECT_EQ(plan.status, 0) << plan.err;
  EXPECT_NE(plan.err.find("not of the fuselage skin"), std::string::npos) << plan.err;
  // --strict: exit 2, one line, the previous assets untouched.
  const CliResult strict =
      runCli(args({"prepare", mesh.string(), "--segment", "rules", "--strict", "-q", "-o", out.string()}), d / "c5");
  EXPECT_EQ(strict.status, 2);
  EXPECT_EQ(lineCount(strict.err), 1u) << strict.err;
  EXPECT_NE(strict.err.find(mesh.string()), std::string::npos) << strict.err;
  EXPECT_EQ(slurp(out / "labels.png"), labels);
  // Bad option values name the option.
  const CliResult bad = runCli(args({"prepare", mesh.string(), "--segment", "names", "-o", out.string()}), d / "c6");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--segment"), std::string::npos) << bad.err;
  const CliResult up = runCli(args({"prepare", mesh.string(), "--up", "-q", "-o", out.string()}), d / "c7");
  EXPECT_EQ(up.status, 2);
}

TEST(SegmentCli, UpTakesAxisNames) {
  const fs::path d = tempDir("seg-cli-up");
  const fs::path mesh = writeBody(d);
  const CliResult a = runCli(args({"prepare", mesh.string(), "--up", "+y", "-q", "-o", (d / "a").string()}), d / "c1");
  const CliResult b = runCli(args({"prepare", mesh.string(), "--up", "0,1,0", "-q", "-o", (d / "b").string()}), d / "c2");
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  EXPECT_EQ(slurp(d / "a" / "labels.png"), slurp(d / "b" / "labels.png"));
  EXPECT_EQ(slurp(d / "a" / "radius.tiff"), slurp(d / "b" / "radius.tiff"));
  const CliResult bad = runCli(args({"prepare", mesh.string(), "--up", "auto", "-q", "-o", (d / "c").string()}), d / "c3");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--up"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(d / "c"));
  // Along the barrel's axis (x here), or nearly: no up to take, said so.
  for (const char* along : {"x", "-x", "1,0.05,0"}) {
    const CliResult par = runCli(args({"prepare", mesh.string(), "--up", along, "-q", "-o", (d / "c").string()}), d / "c4");
    EXPECT_EQ(par.status, 2) << along;
    EXPECT_NE(par.err.find("--up"), std::string::npos) << par.err;
    EXPECT_NE(par.err.find("axis"), std::string::npos) << par.err;
    EXPECT_FALSE(fs::exists(d / "c"));
  }
  // -y turns the grid over: the same cells, in another order.
  const CliResult down = runCli(args({"prepare", mesh.string(), "--up", "-y", "-q", "-o", (d / "e").string()}), d / "c5");
  ASSERT_EQ(down.status, 0) << down.err;
  EXPECT_EQ(fs::file_size(d / "e" / "radius.tiff"), fs::file_size(d / "a" / "radius.tiff"));
}
