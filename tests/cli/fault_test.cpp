// Faults while writing outputs (issue 7): an output folder that cannot be
// written, a full disk, and a run killed with SIGKILL in the middle of
// writing assets or a plan. The rule: exit 2 with one line naming the file
// (or, for a kill, nothing to say), every earlier output folder byte for
// byte as it was, and no half-written output left where a user or another
// command would take it for a real one. What a kill leaves is a hidden
// `.<name>.tmp-<pid>-<n>` sibling, which the next write to the same target
// removes (AtomicDir, cleanStale).
#include <sys/mount.h>

#include <chrono>
#include <thread>

#include "../support/sanitized.hpp"
#include "bad_input.hpp"

namespace fs = std::filesystem;
using namespace climbcover::clitest;

namespace {

std::vector<std::string> prepareArgs(const fs::path& out, const std::string& dz = "0.24") {
  return {"prepare", exampleDir() + "aircraft.obj", "--rules", exampleDir() + "rules.yaml", "--dz", dz, "-q",
          "-o", out.string()};
}

// The grid of the kill tests, which run a command about 22 times: the
// paper's at full speed; twice as coarse in both directions under the
// sanitizers, where the writes they interrupt are the same code, only fewer
// cells and points. The angle matters most: the densified cloud's spacing
// follows rho_max * dtheta, and at 3.6 degrees a prepare under ASan+UBSan
// cost about 20 s of CPU (412 s for the assets test, of its 600 s timeout).
#ifdef CLIMBCOVER_SANITIZED
const std::string kKillDz = "0.48", kKillOldDz = "0.6", kKillDtheta = "7.2";
#else
const std::string kKillDz = "0.24", kKillOldDz = "0.3", kKillDtheta = "3.6";
#endif

std::vector<std::string> killPrepareArgs(const fs::path& out, const std::string& dz) {
  auto args = prepareArgs(out, dz);
  args.insert(args.end() - 3, {"--dtheta-deg", kKillDtheta});
  return args;
}

// Files in the first temporary sibling of `name`, or -1 when there is none.
int tempFiles(const fs::path& dir, const std::string& name) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir, ec)) {
    const std::string n = e.path().filename().string();
    if (n.rfind("." + name + ".tmp-", 0) != 0) continue;
    int k = 0;
    for (fs::directory_iterator it(e.path(), ec), end; !ec && it != end; it.increment(ec)) ++k;
    return k;
  }
  return -1;
}

// A tmpfs of `kib` KiB mounted on `dir` for the test, when the test may
// mount (root in a container that allows it); unmounted at the end.
class TinyFs {
 public:
  TinyFs(const fs::path& dir, int kib) : dir_(dir) {
    fs::create_directories(dir);
    const std::string opts = "size=" + std::to_string(kib) + "k";
    mounted_ = ::mount("tmpfs", dir.c_str(), "tmpfs", 0, opts.c_str()) == 0;
  }
  ~TinyFs() {
    if (mounted_) ::umount2(dir_.c_str(), MNT_DETACH);
  }
  bool mounted() const { return mounted_; }
  bool remountReadOnly() const {
    return ::mount("tmpfs", dir_.c_str(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
  }

 private:
  fs::path dir_;
  bool mounted_ = false;
};

// What a kill trigger saw, for the test's own check that some kills really
// landed while files were being written.
struct KillOutcome {
  CliResult result;
  int temp_files_at_kill = -1;  // -1: no temporary folder existed at the kill
};

// Starts `args`, waits until `ready()` or `after` has passed, and kills it.
KillOutcome killWhen(const Scratch& s, const std::vector<std::string>& args, const fs::path& dir,
                     const std::string& name, const std::function<bool()>& ready, std::chrono::milliseconds after) {
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = startCli(args, s / "kill");
  KillOutcome k;
  int ws = 0;
  while (::waitpid(pid, &ws, WNOHANG) == 0) {
    if ((ready && ready()) || (!ready && std::chrono::steady_clock::now() - t0 >= after) ||
        std::chrono::steady_clock::now() - t0 > std::chrono::seconds(300)) {
      k.temp_files_at_kill = tempFiles(dir, name);
      ::kill(pid, SIGKILL);
      break;
    }
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  k.result = waitCli(pid, s / "kill");
  return k;
}

// The kill test for one command writing `dir / name`: `before` is what the
// folder holds, `after` what a complete run writes. Kills at the moments
// the temporary folder appears and fills, and at fractions of a full run.
void killDuringWrites(const Scratch& s, const std::vector<std::string>& args, const fs::path& dir,
                      const std::string& name, const Snapshot& before, const Snapshot& after,
                      std::chrono::milliseconds full_run) {
  ASSERT_NE(before, after) << "the test needs the new output to differ from the old";
  std::vector<std::pair<std::string, KillOutcome>> kills;
  for (int files : {0, 1, 2, 3, 4})
    kills.emplace_back("temporary folder with " + std::to_string(files) + "+ files",
                       killWhen(s, args, dir, name, [&, files] { return tempFiles(dir, name) >= files; }, {}));
  for (double f : {0.3, 0.6, 0.9, 0.97, 1.02}) {
    const auto at = std::chrono::milliseconds(long(f * double(full_run.count())));
    kills.emplace_back("after " + std::to_string(at.count()) + " ms", killWhen(s, args, dir, name, nullptr, at));
  }
  int mid_write = 0;
  for (const auto& [when, k] : kills) {
    SCOPED_TRACE("kill " + when);
    EXPECT_FALSE(k.result.hung);
    const Snapshot now = snapshot(dir / name);
    // Complete, old or new: never a mix, never missing.
    EXPECT_TRUE(now == before || now == after) << "the output folder is neither the old nor the new one";
    if (k.temp_files_at_kill >= 0 && now == before) ++mid_write;
    // Only hidden temporary siblings may be left, never a visible partial folder.
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string n = e.path().filename().string();
      if (n == name || n.rfind(".", 0) == 0) continue;
      ADD_FAILURE() << "left behind: " << n;
    }
    for (const std::string& n : siblingsOf(dir, name))
      EXPECT_EQ(n.rfind("." + name + ".tmp-", 0), 0u) << "unexpected sibling " << n;
    // The next complete run removes the leftovers of the killed one.
    const CliResult again = runCli(args, s / "capture");
    ASSERT_EQ(again.status, 0) << again.err;
    EXPECT_EQ(siblingsOf(dir, name), std::vector<std::string>{}) << "leftovers survive the next run";
    EXPECT_EQ(snapshot(dir / name), after);
    // Back to the old output for the next kill.
    fs::remove_all(dir / name);
    for (const auto& [file, bytes] : before) {
      fs::create_directories((dir / name / file).parent_path());
      std::ofstream(dir / name / file, std::ios::binary) << bytes;
    }
  }
  EXPECT_GE(mid_write, 3) << "too few kills landed while the output was being written";
}

}  // namespace

TEST(Fault, OutputFolderThatCannotBeWritten) {
  Scratch s;
  // /proc refuses new entries even for root (a chmod-ed folder would not).
  expectRefused(s, prepareArgs("/proc/climbcover-test/assets"), {"/proc/climbcover-test/assets"});
  const fs::path file = s.file("not-a-folder", "x");
  expectRefused(s, prepareArgs(file), {file.string(), "not a folder"});
  EXPECT_EQ(slurp(file), "x");
  expectRefused(s, prepareArgs(file / "assets"), {(file / "assets").string()});
  // Checked before any work: an unreadable mesh is not even opened.
  expectRefused(s, {"prepare", (s / "no-such.obj").string(), "-q", "-o", "/proc/climbcover-test/assets"},
                {"/proc/climbcover-test/assets", "cannot write in /proc"});
}

TEST(Fault, ReadOnlyFilesystemKeepsThePreviousOutput) {
  Scratch s;
  const fs::path mnt = s / "ro";
  TinyFs tiny(mnt, 64 * 1024);
  if (!tiny.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const fs::path mesh = s.file("cyl.obj", cylinderObj("fuselage"));
  ASSERT_EQ(runCli({"prepare", mesh.string(), "-q", "-o", (mnt / "assets").string()}, s / "c").status, 0);
  const Snapshot before = snapshot(mnt / "assets");
  ASSERT_TRUE(tiny.remountReadOnly());
  expectRefused(s, prepareArgs(mnt / "assets"), {(mnt / "assets").string(), "Read-only file system"});
  EXPECT_EQ(snapshot(mnt / "assets"), before);
  EXPECT_EQ(siblingsOf(mnt, "assets"), std::vector<std::string>{});
}

TEST(Fault, FullDiskKeepsThePreviousOutputs) {
  // Small filesystems that hold a cylinder's assets (2.5 MB) and plan
  // (0.6 MB), but not the example's (cloud.pcd alone ~24 MB; plan ~4 MB).
  Scratch s;
  const fs::path a_mnt = s / "tiny-a", p_mnt = s / "tiny-p";
  TinyFs a_fs(a_mnt, 8 * 1024), p_fs(p_mnt, 1536);
  if (!a_fs.mounted() || !p_fs.mounted()) GTEST_SKIP() << "cannot mount a tmpfs here (not root?)";
  const fs::path mesh = s.file("cyl.obj", cylinderObj("fuselage"));
  ASSERT_EQ(runCli({"prepare", mesh.string(), "--dz", "0.5", "-q", "-o", (a_mnt / "assets").string()}, s / "c").status, 0);
  ASSERT_EQ(runCli({"plan", (a_mnt / "assets").string(), "--delta-j", "1", "-q", "-o", (p_mnt / "plan").string()},
                   s / "c").status, 0);
  const Snapshot assets = snapshot(a_mnt / "assets"), plan = snapshot(p_mnt / "plan");
  ASSERT_FALSE(assets.empty());
  ASSERT_FALSE(plan.empty());
  // The cloud is written by PCL, which gives no reason: "disk full" is ours.
  const CliResult r = expectRefused(s, prepareArgs(a_mnt / "assets"), {a_mnt.string()});
  EXPECT_TRUE(r.err.find("No space left on device") != std::string::npos || r.err.find("disk full") != std::string::npos)
      << r.err;
  ASSERT_EQ(runCli(prepareArgs(s / "example"), s / "c").status, 0);
  expectRefused(s, {"plan", (s / "example").string(), "-q", "-o", (p_mnt / "plan").string()},
                {p_mnt.string(), "No space left on device"});
  EXPECT_EQ(snapshot(a_mnt / "assets"), assets);
  EXPECT_EQ(snapshot(p_mnt / "plan"), plan);
  EXPECT_EQ(siblingsOf(a_mnt, "assets"), std::vector<std::string>{});
  EXPECT_EQ(siblingsOf(p_mnt, "plan"), std::vector<std::string>{});
}

TEST(Fault, FileSizeLimitActsLikeAFullDisk) {
  // Without mount rights: RLIMIT_FSIZE makes every write past 1 MB fail.
  Scratch s;
  ASSERT_EQ(runCli(prepareArgs(s / "assets", "0.3"), s / "c").status, 0);
  const Snapshot before = snapshot(s / "assets");
  const CliResult r = waitCli(startCli(prepareArgs(s / "assets"), s / "c", 1 << 20), s / "c");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1u) << r.err;
  // It names the file the user asked for, not the temporary folder.
  EXPECT_NE(r.err.find((s / "assets" / "cloud.pcd").string()), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find(".tmp-"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("disk full"), std::string::npos) << r.err;
  EXPECT_EQ(snapshot(s / "assets"), before);
  EXPECT_EQ(siblingsOf(s.path(), "assets"), std::vector<std::string>{});
}

TEST(Fault, SigkillWhileWritingAssetsKeepsTheOldAssets) {
  Scratch s;
  const fs::path out = s / "out";  // holds only the output and its siblings
  const auto args = killPrepareArgs(out / "assets", kKillDz);
  ASSERT_EQ(runCli(args, s / "c").status, 0);
  const Snapshot after = snapshot(out / "assets");
  ASSERT_EQ(runCli(killPrepareArgs(out / "assets", kKillOldDz), s / "c").status, 0);
  const Snapshot before = snapshot(out / "assets");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(runCli(killPrepareArgs(s / "timing", kKillDz), s / "c").status, 0);
  const auto full = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0);
  fs::remove_all(s / "timing");
  killDuringWrites(s, args, out, "assets", before, after, full);
}

TEST(Fault, SigkillWhileWritingAPlanKeepsTheOldPlan) {
  Scratch s;
  ASSERT_EQ(runCli(killPrepareArgs(s / "assets", kKillDz), s / "c").status, 0);
  const fs::path out = s / "out";
  const std::vector<std::string> args{"plan", (s / "assets").string(), "-q", "-o", (out / "plan").string()};
  ASSERT_EQ(runCli(args, s / "c").status, 0);
  const Snapshot after = snapshot(out / "plan");
  ASSERT_EQ(runCli({"plan", (s / "assets").string(), "--order", "none", "-q", "-o", (out / "plan").string()}, s / "c")
                .status,
            0);
  const Snapshot before = snapshot(out / "plan");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(runCli({"plan", (s / "assets").string(), "-q", "-o", (s / "timing").string()}, s / "c").status, 0);
  const auto full = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::steady_clock::now() - t0);
  fs::remove_all(s / "timing");
  killDuringWrites(s, args, out, "plan", before, after, full);
}
