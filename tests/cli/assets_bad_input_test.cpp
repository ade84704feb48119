// readAssets as a user meets it through `climbcover info` and `plan` (issue
// 7, grid assets): a broken folder gives exit 2 and one line naming the file
// and the field; `plan` then writes no plan folder.
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "bad_input.hpp"

namespace fs = std::filesystem;
using namespace climbcover::clitest;
using nlohmann::json;

namespace {

// A real assets folder from `prepare` on a small cylinder, made once.
class AssetsBadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    scratch_ = new Scratch;
    const fs::path mesh = scratch_->file("cyl.obj", cylinderObj("fuselage"));
    good_ = *scratch_ / "good";
    const CliResult r = runCli({"prepare", mesh.string(), "--dz", "0.5", "-q", "-o", good_.string()}, *scratch_ / "c");
    ASSERT_EQ(r.status, 0) << r.err;
    other_ = *scratch_ / "other";  // the same cylinder on a finer grid: layers of another size
    ASSERT_EQ(runCli({"prepare", mesh.string(), "--dz", "0.25", "-q", "-o", other_.string()}, *scratch_ / "c").status, 0);
  }
  static void TearDownTestSuite() { delete scratch_; }

  // A fresh copy of the good folder to break.
  fs::path copy(const std::string& name) {
    const fs::path d = s_ / name;
    fs::copy(good_, d, fs::copy_options::recursive);
    return d;
  }
  static void editJson(const fs::path& dir, const std::function<void(json&)>& edit) {
    json j = json::parse(slurp(dir / "grid.json"));
    edit(j);
    std::ofstream(dir / "grid.json") << j.dump(2);
  }
  // `info` and `plan` both refuse the folder naming `file` and `fragments`;
  // `plan` leaves no output behind.
  // `info_only` for the many grid.json cases: both commands call the same
  // readAssets, and each run of the binary costs about a second.
  void expectBothRefuse(const fs::path& dir, const fs::path& file, const std::vector<std::string>& fragments,
                        bool info_only = false) {
    std::vector<std::string> want{file.string()};
    want.insert(want.end(), fragments.begin(), fragments.end());
    expectRefused(s_, {"info", dir.string()}, want);
    if (info_only) return;
    expectRefused(s_, {"plan", dir.string(), "-q", "-o", (s_ / "plan").string()}, want);
    EXPECT_FALSE(fs::exists(s_ / "plan"));
  }

  static Scratch* scratch_;
  static fs::path good_, other_;
  Scratch s_;
};
Scratch* AssetsBadInput::scratch_ = nullptr;
fs::path AssetsBadInput::good_, AssetsBadInput::other_;

}  // namespace

TEST_F(AssetsBadInput, TheGoodFolderIsRead) {
  EXPECT_EQ(runCli({"info", good_.string()}, s_ / "c").status, 0);
}

TEST_F(AssetsBadInput, MissingFolderGridJsonOrLayer) {
  expectRefused(s_, {"info", (s_ / "nowhere").string()}, {(s_ / "nowhere").string(), "no such assets folder"});
  const fs::path no_json = copy("no-json");
  fs::remove(no_json / "grid.json");
  expectBothRefuse(no_json, no_json / "grid.json", {"is missing"});
  for (const char* layer : {"labels.png", "radius.tiff", "normals.tiff"}) {
    const fs::path d = copy(std::string("no-") + layer);
    fs::remove(d / layer);
    SCOPED_TRACE(layer);
    expectBothRefuse(d, d / layer, {});
  }
}

TEST_F(AssetsBadInput, MissingKeysWrongTypesUnknownVersion) {
  const struct {
    const char* name;
    std::function<void(json&)> edit;
    std::vector<std::string> fragments;
  } cases[] = {
      {"no-dz", [](json& j) { j.erase("dz"); }, {"\"dz\" is missing"}},
      {"no-frame", [](json& j) { j.erase("frame"); }, {"\"frame\" is missing"}},
      {"no-layers", [](json& j) { j["layers"].erase("radius"); }, {"\"layers\".\"radius\" is missing"}},
      {"string-imax", [](json& j) { j["i_max"] = "100"; }, {"\"i_max\" must be a positive integer"}},
      {"float-jmax", [](json& j) { j["j_max"] = 2.5; }, {"\"j_max\" must be a positive integer"}},
      {"string-dz", [](json& j) { j["dz"] = "0.5"; }, {"\"dz\" must be a number"}},
      {"labels-object", [](json& j) { j["labels"] = json::object(); }, {"\"labels\""}},
      {"version-2", [](json& j) { j["version"] = 2; }, {"\"version\" 2 is unknown"}},
      {"version-text", [](json& j) { j["version"] = "1"; }, {"\"version\" must be an integer"}},
      {"format", [](json& j) { j["format"] = "something-else"; }, {"\"format\""}},
  };
  for (const auto& c : cases) {
    const fs::path d = copy(c.name);
    editJson(d, c.edit);
    SCOPED_TRACE(c.name);
    expectBothRefuse(d, d / "grid.json", c.fragments, /*info_only=*/&c != &cases[0]);
  }
  const fs::path garbage = copy("garbage");
  std::ofstream(garbage / "grid.json") << "{\"format\": \"climbcover-grid\", \"version\": 1, \"i_max\": ";
  expectBothRefuse(garbage, garbage / "grid.json", {"invalid JSON"});
}

TEST_F(AssetsBadInput, NegativeZeroAndAbsurdSizes) {
  const struct {
    const char* name;
    const char* key;
    json value;
    const char* fragment;
  } cases[] = {
      {"neg-imax", "i_max", -100, "\"i_max\" must be a positive integer (got -100)"},
      {"zero-jmax", "j_max", 0, "\"j_max\" must be a positive integer (got 0)"},
      {"neg-dz", "dz", -0.5, "\"dz\" must be a positive number"},
      {"huge-imax", "i_max", 1000000000, "cells exceeds the limit"},
      {"absurd-imax", "i_max", 1e30, "\"i_max\""},
  };
  for (const auto& c : cases) {
    const fs::path d = copy(c.name);
    editJson(d, [&](json& j) {
      j[c.key] = c.value;
      // Keep i_max * dtheta = 2 pi, so the size itself is what is refused.
      if (std::string(c.key) == "i_max" && c.value.is_number_integer() && c.value.get<long long>() > 0)
        j["dtheta"] = 2 * M_PI / c.value.get<double>();
    });
    SCOPED_TRACE(c.name);
    const CliResult r = expectRefused(s_, {"info", d.string()}, {(d / "grid.json").string(), c.fragment});
  }
  // --max-cells: the grid's own size against a smaller limit, before any layer is read.
  const fs::path d = copy("limit");
  fs::remove(d / "radius.tiff");  // would be refused later: the limit must come first
  expectRefused(s_, {"plan", d.string(), "--max-cells", "100", "-q", "-o", (s_ / "plan").string()},
                {(d / "grid.json").string(), "exceeds the limit of 100 (--max-cells)"});
  EXPECT_FALSE(fs::exists(s_ / "plan"));
}

TEST_F(AssetsBadInput, LayersOfTheWrongSizeTypeOrChannels) {
  for (const char* layer : {"labels.png", "radius.tiff", "normals.tiff"}) {
    const fs::path d = copy(std::string("size-") + layer);
    fs::copy_file(other_ / layer, d / layer, fs::copy_options::overwrite_existing);
    SCOPED_TRACE(layer);
    expectBothRefuse(d, d / layer, {});
  }
  json g = json::parse(slurp(good_ / "grid.json"));
  const int rows = g["i_max"], cols = g["j_max"];
  auto writeMat = [](const fs::path& f, const cv::Mat& m) { ASSERT_TRUE(cv::imwrite(f.string(), m)); };
  const fs::path type = copy("type");  // 8-bit radius instead of 32-bit float
  writeMat(type / "radius.tiff", cv::Mat(rows, cols, CV_8UC1, cv::Scalar(2)));
  expectBothRefuse(type, type / "radius.tiff", {"8-bit"});
  const fs::path chan = copy("channels");  // normals with 1 channel
  fs::copy_file(good_ / "radius.tiff", chan / "normals.tiff", fs::copy_options::overwrite_existing);
  expectBothRefuse(chan, chan / "normals.tiff", {"channel"});
  const fs::path grey = copy("grey");  // labels.png as greyscale
  writeMat(grey / "labels.png", cv::Mat(rows, cols, CV_8UC1, cv::Scalar(0)));
  expectBothRefuse(grey, grey / "labels.png", {"greyscale"});
}
