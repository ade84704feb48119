// `climbcover info`, driven through CLI11 exactly as main.cpp does (the
// command file is compiled into this test; main.cpp registers it).
#include <gtest/gtest.h>

#include <iostream>
#include <sstream>

#include "climbcover/core/error.hpp"
#include "info_cmd.hpp"
#include "io_test_util.hpp"

namespace climbcover::cli {
void Output::progress(const std::string& line) const {
  if (!quiet) std::cerr << line << "\n";
}
}  // namespace climbcover::cli

using namespace climbcover;

namespace {
// Runs `climbcover info ARGS...` and returns what it printed on stdout.
std::string runInfo(std::vector<std::string> args) {
  CLI::App app{"test", "climbcover"};
  app.require_subcommand(1);
  cli::Output out;
  cli::addInfo(app, out);
  args.insert(args.begin(), "info");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  std::ostringstream captured;
  auto* old = std::cout.rdbuf(captured.rdbuf());
  try {
    app.parse(args);
  } catch (...) {
    std::cout.rdbuf(old);
    throw;
  }
  std::cout.rdbuf(old);
  return captured.str();
}
}  // namespace

TEST(InfoCommand, PrintsTheSummaryOfAFolder) {
  iotest::TempDir t;
  const io::AssetsFile a = iotest::sampleAssets();
  io::writeAssets(t / "assets", a);
  const std::string s = runInfo({(t / "assets").string()});
  // The summary as `info` reads it back, then the radius guard of issue 17.
  const std::string summary = "assets:      " + (t / "assets").string() + "\n" + io::summary(io::readAssets(t / "assets"));
  ASSERT_EQ(s.substr(0, summary.size()), summary) << s;
  EXPECT_EQ(s.substr(summary.size(), 13), "guard:       ") << s;
  EXPECT_EQ(s.back(), '\n');
  EXPECT_NE(s.find("40 x 25 cells"), std::string::npos) << s;
}

TEST(InfoCommand, JsonOutputParses) {
  iotest::TempDir t;
  io::writeAssets(t / "assets", iotest::sampleAssets());
  const auto j = nlohmann::json::parse(runInfo({(t / "assets").string(), "--json"}));
  EXPECT_EQ(j["assets"], (t / "assets").string());
  EXPECT_EQ(j["i_max"], 40);
  EXPECT_EQ(j["cells"], 1000);
}

TEST(InfoCommand, BadFolderIsAnInputErrorNamingIt) {
  iotest::TempDir t;
  iotest::expectInputError([&] { runInfo({(t / "missing").string()}); }, {(t / "missing").string()});
  io::writeAssets(t / "assets", iotest::sampleAssets());
  iotest::expectInputError([&] { runInfo({(t / "assets").string(), "--max-cells", "10"}); }, {"grid.json", "--max-cells"});
  EXPECT_THROW(runInfo({(t / "assets").string(), "--max-cells", "0"}), CLI::ValidationError);
  EXPECT_THROW(runInfo({}), CLI::RequiredError);
}
