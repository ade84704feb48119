// Outputs that many command-line tests start from (the demo's folder), made
// once per ctest run rather than once per test.
//
// ctest runs every test as its own process, so a `static` or
// `SetUpTestSuite` fixture is rebuilt by each test: test_render_cli made the
// demo seven times, about 20 minutes of CI's sanitizer suite
// (docs/reliability.md, "Cost in CI"). Here a fixture is a folder under
// CLIMBCOVER_BINARY_DIR/test_fixtures/NAME:
// - `climbcover_test(... MAKES_FIXTURE NAME)` registers the ctest test
//   `NAME.fixture`, which runs the executable's `SharedFixture.Make` (ctest's
//   FIXTURES_SETUP); its other tests, and those of every executable declared
//   with `FIXTURES NAME`, run after it (FIXTURES_REQUIRED).
// - Run by hand, outside ctest, a test that finds the folder missing, or
//   older than the binary under test, makes it first.
// Tests read a fixture and never write into it: one that changes files works
// on a copy (copyFixture).
#pragma once
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <system_error>

namespace climbcover::test {

inline std::filesystem::path sharedFixtureDir(const std::string& name) {
  return std::filesystem::path(CLIMBCOVER_BINARY_DIR) / "test_fixtures" / name;
}

namespace detail {
inline const char* kFixtureStamp = ".complete";

// Made after the executable that writes it, by a complete build.
inline bool fixtureIsCurrent(const std::filesystem::path& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const auto stamp = fs::last_write_time(dir / kFixtureStamp, ec);
  if (ec) return false;
  const auto exe = fs::last_write_time(CLIMBCOVER_EXE, ec);
  return !ec && stamp >= exe;
}
}  // namespace detail

// Makes the fixture anew: `build` writes into an empty folder, which then
// replaces the old one whole, so a reader never sees half a fixture.
inline void remakeSharedFixture(const std::string& name, const std::function<void(const std::filesystem::path&)>& build) {
  namespace fs = std::filesystem;
  const fs::path dir = sharedFixtureDir(name);
  const fs::path tmp = dir.string() + ".tmp-" + std::to_string(::getpid());
  fs::remove_all(tmp);
  fs::create_directories(tmp);
  build(tmp);
  if (::testing::Test::HasFailure()) return;  // no stamp: the next test makes it again, and fails the same way
  std::ofstream(tmp / detail::kFixtureStamp) << "made by " << name << " fixture\n";
  fs::remove_all(dir);
  fs::rename(tmp, dir);
}

// The fixture's folder, made first if it is missing or stale.
inline std::filesystem::path sharedFixture(const std::string& name,
                                           const std::function<void(const std::filesystem::path&)>& build) {
  const std::filesystem::path dir = sharedFixtureDir(name);
  if (!detail::fixtureIsCurrent(dir)) remakeSharedFixture(name, build);
  return dir;
}

// A private, writable copy of a fixture's folder (or of one folder in it).
inline std::filesystem::path copyFixture(const std::filesystem::path& from, const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  fs::remove_all(to);
  fs::create_directories(to.parent_path());
  fs::copy(from, to, fs::copy_options::recursive);
  return to;
}

}  // namespace climbcover::test
