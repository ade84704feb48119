// The summary `info` prints: the numbers a user checks first.
#include <gtest/gtest.h>

#include <regex>

#include "io_test_util.hpp"

using namespace climbcover;

namespace {
bool has(const std::string& s, const std::string& frag) { return s.find(frag) != std::string::npos; }
bool line(const std::string& s, const std::string& re) { return std::regex_search(s, std::regex(re)); }
}  // namespace

TEST(Summary, ReportsSizeResolutionLabelsHolesAndSource) {
  io::AssetsFile a = iotest::sampleAssets(100, 10);  // dtheta 3.6 deg
  a.history.push_back({{"action", "import-labels"}, {"input", "edited.png"}});
  const std::string s = io::summary(a);
  EXPECT_TRUE(has(s, "100 x 10 cells")) << s;
  EXPECT_TRUE(has(s, "1000 cells")) << s;
  EXPECT_TRUE(has(s, "dtheta 3.6 deg")) << s;
  EXPECT_TRUE(has(s, "dz 0.24 m")) << s;
  EXPECT_TRUE(has(s, "axial -3.1 .. -0.7 m")) << s;
  // Per label: j == 0 and j == 9 are empty (200 cells, 20 %), j == 1 nose
  // (10 %); the pylon cell lies beyond column 9, so it lists 0 cells.
  EXPECT_TRUE(line(s, R"(0\s+empty\s+200\s+20\.00 %)")) << s;
  EXPECT_TRUE(line(s, R"(1\s+nose\s+100\s+10\.00 %)")) << s;
  EXPECT_TRUE(line(s, R"(2\s+fuselage\s+\d+\s+[0-9.]+ %  traversable)")) << s;
  EXPECT_TRUE(line(s, R"(9\s+pylon\s+0\s+0\.00 %  attached part)")) << s;
  EXPECT_TRUE(has(s, "fuselage")) << s;
  EXPECT_TRUE(has(s, "traversable")) << s;
  EXPECT_TRUE(has(s, "holes:       3 filled from their neighbours, 2 left empty")) << s;
  EXPECT_TRUE(has(s, "source:      models/test/cylinder.ac (sha256 " + io::sha256Hex("cylinder") + ")")) << s;
  EXPECT_TRUE(has(s, "rules:       data/test/rules.yaml")) << s;
  EXPECT_TRUE(has(s, "history:     1 edit, last: import-labels edited.png")) << s;
  EXPECT_TRUE(has(s, "800 cells with a radius (80.00 %)")) << s;
}

TEST(Summary, OmitsWhatTheSourceDoesNotRecord) {
  io::AssetsFile a = iotest::sampleAssets();
  a.source = nlohmann::json::object();
  const std::string s = io::summary(a);
  EXPECT_FALSE(has(s, "holes:")) << s;
  EXPECT_FALSE(has(s, "source:")) << s;
  EXPECT_FALSE(has(s, "history:")) << s;
}

TEST(Summary, JsonHasTheSameCounts) {
  const io::AssetsFile a = iotest::sampleAssets(100, 10);
  const auto j = io::summaryJson(a);
  EXPECT_EQ(j["cells"], 1000);
  EXPECT_NEAR(j["dtheta_deg"].get<double>(), 3.6, 1e-12);
  EXPECT_EQ(j["surface_cells"], 800);
  EXPECT_EQ(j["labels"][0]["name"], "empty");
  EXPECT_EQ(j["labels"][0]["cells"], 200);
  EXPECT_NEAR(j["labels"][0]["percent"].get<double>(), 20.0, 1e-12);
  EXPECT_EQ(j["source"]["holes"]["filled"], 3);
}
