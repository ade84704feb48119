// AtomicDir and the file helpers: an output folder is replaced whole or not
// at all, and write errors name the file.
#include "climbcover/io/atomic_dir.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "io_test_util.hpp"

namespace fs = std::filesystem;
using namespace climbcover;
using climbcover::iotest::expectInputError;
using climbcover::iotest::TempDir;

namespace {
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
    io::AtomicDir d(t / "out");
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
    io::AtomicDir d(t / "out");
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
    io::AtomicDir d(t / "out");
    io::writeFile(d.path() / "fresh.txt", "fresh");
    d.commit();
  }
  EXPECT_EQ(entries(t / "out"), std::vector<std::string>{"fresh.txt"});  // no mixture of old and new
  EXPECT_EQ(entries(t.path()), std::vector<std::string>{"out"});           // the old copy is gone
}

TEST(AtomicDir, CreatesMissingParents) {
  TempDir t;
  io::AtomicDir d(t / "a" / "b" / "out");
  d.commit();
  EXPECT_TRUE(fs::is_directory(t / "a" / "b" / "out"));
}

TEST(AtomicDir, RefusesATargetThatIsAFile) {
  TempDir t;
  io::writeFile(t / "out", "a file");
  expectInputError([&] { io::AtomicDir d(t / "out"); }, {(t / "out").string(), "not a folder"});
  EXPECT_EQ(io::readFile(t / "out"), "a file");
}

TEST(AtomicDir, RefusesAnUnwritableParent) {
  // /proc refuses new entries even for root, unlike a chmod-ed folder.
  expectInputError([] { io::AtomicDir d("/proc/climbcover-test/out"); }, {"/proc/climbcover-test/out"});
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

TEST(ReadFile, ReadsBinaryExactlyAndNamesMissingFiles) {
  TempDir t;
  const std::string bytes("a\0b\r\n\xff", 6);
  io::writeFile(t / "bin", bytes);
  EXPECT_EQ(io::readFile(t / "bin"), bytes);
  expectInputError([&] { io::readFile(t / "missing.png"); }, {"missing.png", "cannot be opened"});
  expectInputError([&] { io::readFile(t.path()); }, {t.path().string(), "is a folder"});
}
