// Output folders (-o) are replaced whole, so climbcover must never replace
// one that holds anything it did not write: `plan assets -o .` used to wipe
// the working folder. Track and label import, which add to a folder, keep
// what else it holds.
#include <gtest/gtest.h>

#include "bad_input.hpp"
#include "cli_run.hpp"

using namespace climbcover::clitest;
namespace fs = std::filesystem;

namespace {

// A small prepared cylinder and its plan: the fixture every case starts from.
struct Prepared {
  Scratch s;
  fs::path assets = s / "assets", plan = s / "plan";
  Prepared() {
    const fs::path mesh = s.file("cyl.obj", cylinderObj("fuselage"));
    EXPECT_EQ(runCli({"prepare", mesh.string(), "--dz", "0.5", "-q", "-o", assets.string()}, s / "c").status, 0);
    EXPECT_EQ(runCli({"plan", assets.string(), "--delta-j", "1", "-q", "-o", plan.string()}, s / "c").status, 0);
  }
  // A folder of the user's: one file of theirs.
  fs::path userFolder(const std::string& name) const {
    const fs::path d = s / name;
    fs::create_directories(d);
    std::ofstream(d / "mine.txt") << "the user's";
    return d;
  }
};

}  // namespace

TEST(OutputFolder, AFolderHoldingTheUsersFilesIsNeverReplaced) {
  Prepared p;
  const fs::path work = p.userFolder("work");
  const Snapshot before = snapshot(work), assets = snapshot(p.assets), plan = snapshot(p.plan);
  const std::string why = "holds 'mine.txt', which is not part of ";
  const fs::path mesh = p.s / "cyl.obj";
  expectRefused(p.s, {"prepare", mesh.string(), "--dz", "0.5", "-o", work.string()}, {work.string(), why + "an assets folder"});
  expectRefused(p.s, {"plan", p.assets.string(), "-o", work.string()}, {work.string(), why + "a plan folder"});
  expectRefused(p.s, {"render", p.plan.string(), "-o", work.string()}, {work.string(), why + "a folder of climbcover figures"});
  expectRefused(p.s, {"track", p.plan.string(), "-o", work.string()}, {work.string(), why + "a track folder"});
  // Each other's folders are foreign too: a plan written over its assets,
  // figures over the plan they show.
  expectRefused(p.s, {"plan", p.assets.string(), "-o", p.assets.string()}, {p.assets.string(), "holds 'cloud.pcd'"});
  expectRefused(p.s, {"render", p.assets.string(), "--delta-j", "1", "-o", p.plan.string()},
                {p.plan.string(), "holds 'path.csv'"});
  EXPECT_EQ(snapshot(work), before);
  EXPECT_EQ(snapshot(p.assets), assets);
  EXPECT_EQ(snapshot(p.plan), plan);
}

TEST(OutputFolder, ADotOutputIsTheWorkingFolder) {
  Prepared p;
  const fs::path work = p.userFolder("here");
  // -o . from inside the user's folder: the same refusal, nothing touched.
  const Snapshot before = snapshot(work);
  const fs::path here = fs::current_path();
  fs::current_path(work);
  const CliResult r = runCli({"plan", p.assets.string(), "--delta-j", "1", "-q", "-o", "."}, p.s / "c");
  fs::current_path(here);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("holds 'mine.txt'"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(work), before);
}

TEST(OutputFolder, RewritingItsOwnFolderStillWorks) {
  Prepared p;
  EXPECT_EQ(runCli({"plan", p.assets.string(), "--delta-j", "1", "-q", "-o", p.plan.string()}, p.s / "c").status, 0);
  EXPECT_EQ(runCli({"render", p.plan.string(), "-q", "-o", (p.s / "fig").string()}, p.s / "c").status, 0);
  EXPECT_EQ(runCli({"render", p.plan.string(), "-q", "-o", (p.s / "fig").string()}, p.s / "c").status, 0);
  // An empty folder the user made for it is fine.
  fs::create_directories(p.s / "empty");
  EXPECT_EQ(runCli({"plan", p.assets.string(), "--delta-j", "1", "-q", "-o", (p.s / "empty").string()}, p.s / "c").status,
            0);
  EXPECT_TRUE(fs::exists(p.s / "empty" / "path.csv"));
}

TEST(OutputFolder, TrackKeepsWhatElseThePlanFolderHolds) {
  Prepared p;
  std::ofstream(p.plan / "notes.txt") << "the user's";
  const Snapshot before = snapshot(p.plan);
  const CliResult r = runCli({"track", p.plan.string(), "-q"}, p.s / "c");
  ASSERT_EQ(r.status, 0) << r.err;
  const Snapshot after = snapshot(p.plan);
  // Everything that was there is there unchanged, and the two track files
  // came in together.
  for (const auto& entry : before) EXPECT_NE(std::find(after.begin(), after.end(), entry), after.end()) << entry.first;
  EXPECT_EQ(after.size(), before.size() + 2);
  EXPECT_TRUE(fs::exists(p.plan / "track.csv"));
  EXPECT_TRUE(fs::exists(p.plan / "track.json"));
  EXPECT_EQ(siblingsOf(p.s.path(), "plan"), std::vector<std::string>{});
  // The same folder named with -o is still an update, not a replacement.
  ASSERT_EQ(runCli({"track", p.plan.string(), "-q", "-o", p.plan.string()}, p.s / "c").status, 0);
  EXPECT_TRUE(fs::exists(p.plan / "notes.txt"));
}
