// Shared by the bad-input tests of the command line (issue 7): a scratch
// folder per test and the one check every refusal must pass.
#pragma once
#include <gtest/gtest.h>
#include <stdlib.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli_run.hpp"

namespace climbcover::clitest {

class Scratch {
 public:
  Scratch() {
    std::string tmpl = (std::filesystem::temp_directory_path() / "climbcover-bad-XXXXXX").string();
    if (!::mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    dir_ = tmpl;
  }
  ~Scratch() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  std::filesystem::path operator/(const std::string& s) const { return dir_ / s; }
  const std::filesystem::path& path() const { return dir_; }
  // Writes `bytes` to a file in the scratch folder and returns its path.
  std::filesystem::path file(const std::string& name, const std::string& bytes) const {
    std::ofstream(dir_ / name, std::ios::binary) << bytes;
    return dir_ / name;
  }

 private:
  std::filesystem::path dir_;
};

inline std::string argsText(const std::vector<std::string>& args) {
  std::string s = "climbcover";
  for (const auto& a : args) s += " " + a;
  return s;
}

// The rule of issue 7 for bad input: exit status 2, no signal, no hang, one
// line on stderr that starts with "climbcover: " and holds every fragment
// (the file, and the field, line or pixel and what is wrong).
inline CliResult expectRefused(const Scratch& s, const std::vector<std::string>& args,
                               const std::vector<std::string>& fragments) {
  const CliResult r = runCli(args, s / "capture");
  const std::string cmd = argsText(args);
  EXPECT_FALSE(r.hung) << cmd << " hung";
  EXPECT_EQ(r.signal, 0) << cmd << " died of signal " << r.signal << "\n" << r.err;
  EXPECT_EQ(r.status, 2) << cmd << "\n" << r.err;
  EXPECT_EQ(lineCount(r.err), 1u) << cmd << "\n" << r.err;
  EXPECT_EQ(r.err.rfind("climbcover: ", 0), 0u) << cmd << "\n" << r.err;
  for (const auto& f : fragments) EXPECT_NE(r.err.find(f), std::string::npos) << cmd << "\nmissing: " << f << "\n" << r.err;
  return r;
}

// For inputs that may be either read or refused (a file cut at a line
// boundary can still be a valid mesh): exit 0, or a refusal as above.
inline void expectReadOrRefused(const Scratch& s, const std::vector<std::string>& args, const std::string& file) {
  const CliResult r = runCli(args, s / "capture");
  const std::string cmd = argsText(args);
  EXPECT_FALSE(r.hung) << cmd << " hung";
  EXPECT_EQ(r.signal, 0) << cmd << " died of signal " << r.signal << "\n" << r.err;
  EXPECT_TRUE(r.status == 0 || r.status == 2) << cmd << " exit " << r.status << "\n" << r.err;
  if (r.status == 2) {
    EXPECT_EQ(lineCount(r.err), 1u) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << cmd << "\n" << r.err;
  }
}

// An OBJ cylinder about x (radius 2, length 10) named `part`, shifted by `offset`.
inline std::string cylinderObj(const std::string& part, double offset = 0, int facets = 24) {
  std::string s = "o " + part + "\n";
  char buf[160];
  for (int st = 0; st <= 4; ++st)
    for (int k = 0; k < facets; ++k) {
      const double a = 2 * M_PI * k / facets;
      std::snprintf(buf, sizeof buf, "v %.17g %.17g %.17g\n", offset + 2.5 * st, offset + 2 * std::cos(a),
                    offset + 2 * std::sin(a));
      s += buf;
    }
  for (int st = 0; st < 4; ++st)
    for (int k = 0; k < facets; ++k) {
      const int a = st * facets + k + 1, b = st * facets + (k + 1) % facets + 1, c = a + facets, d = b + facets;
      s += "f " + std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b) + "\n";
      s += "f " + std::to_string(b) + " " + std::to_string(c) + " " + std::to_string(d) + "\n";
    }
  return s;
}

inline const std::string& exampleDir() {
  static const std::string d = std::string(CLIMBCOVER_SOURCE_DIR) + "/data/example/";
  return d;
}

}  // namespace climbcover::clitest
