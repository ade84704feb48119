// AtomicDir and the file helpers: an output folder is replaced whole or not
// at all, and write errors name the file.
#include "climbcover/io/atomic_dir.hpp"

#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <fstream>

#include "climbcover/core/error.hpp"
#include "io_test_util.hpp"

namespace fs = std::filesystem;
using namespace climbcover;
using climbcover::iotest::expectInputError;
using climbcover::iotest::TempDir;

namespace {
// The names these tests' folders hold.
const io::FolderKind kTestKind{"a test folder",
                               {"a.txt", "old.txt", "new.txt", "stale.txt", "fresh.txt", "current.txt", "previous.txt",
                                "n.txt"}};

// Everything in `dir` except the names listed: leftovers of temp folders.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}
}  // namespace

TEST(AtomicDir, CommitCreatesTheFolderAndLeavesNoTemporary) {
  TempDir t;
  {
    io::AtomicDir d(t / "out", kTestKind);
    EXPECT_FALSE(fs::exists(t / "out"));  // nothing visible before commit
    EXPECT_EQ(d.path().parent_path(), t.path());
    io::writeFile(d.path() / "a.txt", "hello");
    d.commit();
  }
  EXPECT_EQ(io::readFile(t / "out" / "a.txt"), "hello");
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});
}

TEST(AtomicDir, WithoutCommitTheOldFolderIsUntouched) {
  TempDir t;
  fs::create_directory(t / "out");
  io::writeFile(t / "out" / "old.txt", "old");
  {
    io::AtomicDir d(t / "out", kTestKind);
    io::writeFile(d.path() / "new.txt", "new");
    // destroyed without commit(), like a run that fails half way
  }
  EXPECT_EQ(entries(t / "out"), std::vector<std::string>{"old.txt"});
  EXPECT_EQ(io::readFile(t / "out" / "old.txt"), "old");
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});
}

TEST(AtomicDir, CommitReplacesAnExistingFolderWhole) {
  TempDir t;
  fs::create_directory(t / "out");
  io::writeFile(t / "out" / "stale.txt", "stale");
  {
    io::AtomicDir d(t / "out", kTestKind);
    io::writeFile(d.path() / "fresh.txt", "fresh");
    d.commit();
  }
  EXPECT_EQ(entries(t / "out"), std::vector<std::string>{"fresh.txt"});  // no mixture of old and new
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});           // the old copy is gone
}

namespace {
// The pid of a process that has just exited: what a SIGKILLed run leaves in
// the names of its temporaries.
pid_t deadPid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  ::waitpid(pid, nullptr, 0);
  return pid;
}
}  // namespace

TEST(AtomicDir, LeftoversOfKilledRunsAreRemovedByTheNextWrite) {
  TempDir t;
  fs::create_directory(t / "out");
  io::writeFile(t / "out" / "current.txt", "current");
  const std::string dead = std::to_string(deadPid());
  const fs::path half = t / (".out.tmp-" + dead + "-0");  // a run killed while writing
  fs::create_directory(half);
  io::writeFile(half / "partial.txt", "par");
  const fs::path live = t / ".out.tmp-1-0";  // pid 1 is alive: someone is writing right now
  fs::create_directory(live);
  const fs::path other = t / (".other.tmp-" + dead + "-0");  // another target's: not ours to touch
  fs::create_directory(other);
  {
    io::AtomicDir d(t / "out", kTestKind);
    EXPECT_FALSE(fs::exists(half));
    EXPECT_TRUE(fs::exists(live));
    EXPECT_TRUE(fs::exists(other));
    EXPECT_EQ(io::readFile(t / "out" / "current.txt"), "current");  // the target itself is untouched
  }
  EXPECT_EQ(entries(t.path()), (std::vector<std::string>{".other.tmp-" + dead + "-0", ".out.tmp-1-0", "out"}));
}

TEST(AtomicDir, OldFolderOfACommitKilledBetweenRenamesIsPutBack) {
  // Without RENAME_EXCHANGE the old folder is moved aside before the new
  // one moves in; a kill between the two leaves only `.out.old-<pid>-<n>`.
  TempDir t;
  const std::string dead = std::to_string(deadPid());
  const fs::path aside = t / (".out.old-" + dead + "-3");
  fs::create_directory(aside);
  io::writeFile(aside / "previous.txt", "previous");
  const fs::path half = t / (".out.tmp-" + dead + "-2");
  fs::create_directory(half);
  { io::AtomicDir d(t / "out", kTestKind); }  // not committed: only the repair is seen
  EXPECT_EQ(io::readFile(t / "out" / "previous.txt"), "previous");
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});
}

TEST(AtomicDir, CommitOverAnExistingFolderLeavesNoSibling) {
  // The exchange leaves the old folder under the temporary name; it must go.
  TempDir t;
  for (int k = 0; k < 3; ++k) {
    io::AtomicDir d(t / "out", kTestKind);
    io::writeFile(d.path() / "n.txt", std::to_string(k));
    d.commit();
    EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});
    EXPECT_EQ(io::readFile(t / "out" / "n.txt"), std::to_string(k));
  }
}

TEST(AtomicDir, CreatesMissingParents) {
  TempDir t;
  io::AtomicDir d(t / "a" / "b" / "out", kTestKind);
  d.commit();
  EXPECT_TRUE(fs::is_directory(t / "a" / "b" / "out"));
}

TEST(AtomicDir, RefusesATargetThatIsAFile) {
  TempDir t;
  io::writeFile(t / "out", "a file");
  expectInputError([&] { io::AtomicDir d(t / "out", kTestKind); }, {(t / "out").string(), "not a folder"});
  EXPECT_EQ(io::readFile(t / "out"), "a file");
}

TEST(AtomicDir, RefusesAnUnwritableParent) {
  // /proc refuses new entries even for root, unlike a chmod-ed folder.
  expectInputError([] { io::AtomicDir d("/proc/climbcover-test/out", kTestKind); }, {"/proc/climbcover-test/out"});
}

// What a command checks before its work: the constructor's refusals that
// need no output, and nothing written on the way (the probe folder goes).
TEST(AtomicDir, CheckReplaceableRefusesWhatTheConstructorWouldAndLeavesNothing) {
  TempDir t;
  io::writeFile(t / "file", "a file");
  expectInputError([&] { io::AtomicDir::checkReplaceable(t / "file", kTestKind); }, {(t / "file").string(), "not a folder"});
  expectInputError([&] { io::AtomicDir::checkReplaceable(t / "file" / "out", kTestKind); },
                   {(t / "file" / "out").string(), "not a folder"});
  expectInputError([] { io::AtomicDir::checkReplaceable("/proc/climbcover-test/out", kTestKind); },
                   {"/proc/climbcover-test/out", "cannot write in /proc"});
  io::AtomicDir::checkReplaceable(t / "a" / "b" / "out", kTestKind);  // missing parents are fine: made later
  io::AtomicDir::checkReplaceable(t / "out", kTestKind);
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"file"});
}

TEST(AtomicDir, ProbeLeftByAKilledCheckIsRemovedByTheNextWrite) {
  TempDir t;
  const fs::path probe = t / (".out.probe-" + std::to_string(deadPid()) + "-0");
  fs::create_directory(probe);
  { io::AtomicDir d(t / "out", kTestKind); }
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{});
}

TEST(AtomicDir, ErrorsWhileFillingNameTheTargetNotTheTemporary) {
  TempDir t;
  io::AtomicDir d(t / "out", kTestKind);
  const std::string tmp = d.path().string();
  try {
    d.fill([](const fs::path& dir) {
      io::writeFile(dir / "a.txt", "x");
      throw InputError((dir / "b.txt").string(), "disk full (and again " + (dir / "c").string() + ")");
    });
    FAIL() << "fill swallowed the error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (t / "out" / "b.txt").string() + ": disk full (and again " + (t / "out" / "c").string() + ")");
  }
  // Other failures pass through untouched, and nothing was committed.
  EXPECT_THROW(d.fill([](const fs::path&) { throw std::runtime_error("bug"); }), std::runtime_error);
  EXPECT_FALSE(fs::exists(t / "out"));
  EXPECT_TRUE(fs::exists(fs::path(tmp) / "a.txt"));
}

TEST(AtomicDir, RefusesToReplaceAFolderHoldingSomethingElse) {
  // `plan assets -o .` used to replace the working folder, the user's files
  // with it.
  TempDir t;
  fs::create_directories(t / "out");
  io::writeFile(t / "out" / "a.txt", "ours");
  io::writeFile(t / "out" / "notes.txt", "the user's");
  io::writeFile(t / "out" / "more.txt", "the user's too");
  const std::string why = "holds 'more.txt' and 1 more, which is not part of a test folder";
  expectInputError([&] { io::AtomicDir::checkReplaceable(t / "out", kTestKind); }, {(t / "out").string(), why});
  expectInputError([&] { io::AtomicDir d(t / "out", kTestKind); }, {(t / "out").string(), why});
  EXPECT_EQ(entries(t / "out"), (std::vector<std::string>{"a.txt", "more.txt", "notes.txt"}));
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});  // no temporary left
  // "." names the same folder.
  const fs::path here = fs::current_path();
  fs::current_path(t / "out");
  EXPECT_THROW(io::AtomicDir::checkReplaceable(".", kTestKind), InputError);
  fs::current_path(here);
  // An empty folder, or one holding only the kind's files, is replaceable.
  fs::remove(t / "out" / "notes.txt");
  fs::remove(t / "out" / "more.txt");
  EXPECT_NO_THROW(io::AtomicDir::checkReplaceable(t / "out", kTestKind));
  EXPECT_NO_THROW(io::AtomicDir::checkReplaceable(t / "missing", kTestKind));
}

TEST(AtomicDir, UpdateCarriesOverEverythingButTheRewrittenFiles) {
  TempDir t;
  fs::create_directories(t / "out");
  io::writeFile(t / "out" / "a.txt", "old a");
  io::writeFile(t / "out" / "notes.txt", "the user's");
  fs::create_directories(t / "out" / "sub");
  io::writeFile(t / "out" / "sub" / "deep.txt", "deep");
  {
    io::AtomicDir d(t / "out", io::FolderKind{"a test folder", {"a.txt"}}, io::Existing::update);
    EXPECT_FALSE(fs::exists(d.path() / "a.txt"));  // the writer's to write
    io::writeFile(d.path() / "a.txt", "new a");
    d.commit();
  }
  EXPECT_EQ(io::readFile(t / "out" / "a.txt"), "new a");
  EXPECT_EQ(io::readFile(t / "out" / "notes.txt"), "the user's");
  EXPECT_EQ(io::readFile(t / "out" / "sub" / "deep.txt"), "deep");
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});
}

// Carried-over files are hard links to the old folder's (nothing copied or
// synced again, issue 15). A writer that rewrites such a name must not
// reach into the old folder: until the commit it stays as it was, and an
// abandoned update leaves it whole.
TEST(AtomicDir, UpdateLinksCarriedFilesAndRewritingOneLeavesTheOldFolderWhole) {
  TempDir t;
  fs::create_directories(t / "out");
  io::writeFile(t / "out" / "notes.txt", "the user's");
  io::writeFile(t / "out" / "log.txt", "old log");
  const io::FolderKind kind{"a test folder", {"a.txt"}};
  {
    io::AtomicDir d(t / "out", kind, io::Existing::update);
    EXPECT_TRUE(fs::equivalent(d.path() / "notes.txt", t / "out" / "notes.txt"));  // the same inode
    io::writeFile(d.path() / "log.txt", "new log");  // not the writer's name, but written anyway
    EXPECT_EQ(io::readFile(t / "out" / "log.txt"), "old log");
    EXPECT_EQ(io::readFile(d.path() / "log.txt"), "new log");
    // no commit: abandoned
  }
  EXPECT_EQ(io::readFile(t / "out" / "log.txt"), "old log");
  EXPECT_EQ(io::readFile(t / "out" / "notes.txt"), "the user's");
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});
  {
    io::AtomicDir d(t / "out", kind, io::Existing::update);
    io::writeFile(d.path() / "a.txt", "new a");
    d.commit();
  }
  EXPECT_EQ(io::readFile(t / "out" / "a.txt"), "new a");
  EXPECT_EQ(io::readFile(t / "out" / "notes.txt"), "the user's");
  EXPECT_EQ(fs::hard_link_count(t / "out" / "notes.txt"), 1u);  // the old folder's link is gone with it
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});
}

TEST(WriteFile, ReportsAFullDiskNamingTheFile) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "/dev/full not available";
  expectInputError([] { io::writeFile("/dev/full", std::string(1 << 16, 'x')); }, {"/dev/full", "write failed"});
}

TEST(WriteFile, ReportsAMissingFolderNamingTheFile) {
  TempDir t;
  expectInputError([&] { io::writeFile(t / "no" / "such" / "f.txt", "x"); }, {"f.txt", "cannot open"});
}

TEST(WriteFileAtomic, ReplacesContentAndLeavesNoTemporary) {
  TempDir t;
  io::writeFileAtomic(t / "f.txt", "one");
  io::writeFileAtomic(t / "f.txt", "two");
  EXPECT_EQ(io::readFile(t / "f.txt"), "two");
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"f.txt"});
}

TEST(WriteFileAtomic, RemovesTheTemporaryOfAKilledWrite) {
  TempDir t;
  const fs::path stale = t / (".f.txt.tmp-" + std::to_string(deadPid()) + "-0");
  io::writeFile(stale, "half");
  io::writeFileAtomic(t / "f.txt", "whole");
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"f.txt"});
}

TEST(ReadFile, ReadsBinaryExactlyAndNamesMissingFiles) {
  TempDir t;
  const std::string bytes("a\0b\r\n\xff", 6);
  io::writeFile(t / "bin", bytes);
  EXPECT_EQ(io::readFile(t / "bin"), bytes);
  expectInputError([&] { io::readFile(t / "missing.png"); }, {"missing.png", "cannot be opened"});
  expectInputError([&] { io::readFile(t.path()); }, {t.path().string(), "is a folder"});
}
