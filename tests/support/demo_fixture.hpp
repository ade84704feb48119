// The demo's folder (`climbcover demo -q -o DIR`: assets, its five plans,
// coverage, render), shared read-only by the command-line tests that start
// from it; see shared_fixture.hpp. test_render_cli makes it
// (MAKES_FIXTURE demo); test_track_cli reads it too (FIXTURES demo).
#pragma once
#include <gtest/gtest.h>

#include <filesystem>

#include "cli_shell.hpp"
#include "shared_fixture.hpp"

namespace climbcover::test {

inline void makeDemo(const std::filesystem::path& dir) {
  const ShellResult r = run("demo -q -o " + (dir / "demo").string());
  ASSERT_EQ(r.status, 0) << r.err;
}

// DIR of `demo -o DIR`.
inline std::filesystem::path demoFixture() { return sharedFixture("demo", makeDemo) / "demo"; }

}  // namespace climbcover::test
