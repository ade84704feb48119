// Test helper: runs the climbcover binary (CLIMBCOVER_EXE, defined by the
// test's CMakeLists.txt) with `args`, a shell fragment, and captures both
// streams, as a user meets the command line. For a deadline, no shell, a
// file-size limit or a SIGKILL at a chosen moment, see tests/cli/cli_run.hpp.
#pragma once
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace climbcover::test {

struct ShellResult {
  int status = -1;  // exit status, or 128 + the signal that ended it
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

inline std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

inline ShellResult run(const std::string& args) {
  namespace fs = std::filesystem;
  // One capture folder per process: ctest runs test executables in parallel.
  const fs::path dir = fs::temp_directory_path() / ("climbcover_cli_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cmd = std::string(CLIMBCOVER_EXE) + " " + args + " >" + (dir / "out").string() + " 2>" +
                          (dir / "err").string() + " </dev/null";
  const int rc = std::system(cmd.c_str());
  ShellResult r;
  r.status = WIFEXITED(rc) ? WEXITSTATUS(rc) : 128 + WTERMSIG(rc);
  r.out = slurp(dir / "out");
  r.err = slurp(dir / "err");
  return r;
}

}  // namespace climbcover::test
