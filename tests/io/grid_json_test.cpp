// grid.json: stable content and key order, exact doubles and frame, and one
// test per refusal, each checking that the message names the file and field.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <chrono>

#include "io_test_util.hpp"

using namespace climbcover;
using iotest::expectInputError;
using nlohmann::json;

namespace {
const std::string kFile = "assets/grid.json";

json sampleJson() { return json::parse(io::gridJsonText(iotest::sampleAssets())); }

// Parses `j` as grid.json and expects a refusal naming the file and `fragments`.
void refused(const json& j, std::vector<std::string> fragments, const io::AssetLimits& limits = {}) {
  fragments.insert(fragments.begin(), kFile);
  expectInputError([&] { io::parseGridJson(j.dump(), kFile, limits); }, fragments);
}
}  // namespace

TEST(GridJson, KeyOrderIsFixedAndHumanFirst) {
  const nlohmann::ordered_json j = io::gridJson(iotest::sampleAssets());
  std::vector<std::string> keys;
  for (auto it = j.begin(); it != j.end(); ++it) keys.push_back(it.key());
  EXPECT_EQ(keys, (std::vector<std::string>{"format", "version", "i_max", "j_max", "dtheta", "dz", "theta_min", "z_min",
                                            "frame", "labels", "layers", "source", "history"}));
  EXPECT_EQ(j["format"], "climbcover-grid");
  EXPECT_EQ(j["version"], 1);
  EXPECT_EQ(j["layers"]["normals"], "normals.tiff");
  EXPECT_EQ(j["labels"].size(), 10u);  // paper table + pylon
  EXPECT_EQ(j["labels"][9]["name"], "pylon");
  EXPECT_EQ(j["labels"][9]["color"], nlohmann::ordered_json({200, 120, 40}));
  EXPECT_EQ(j["labels"][9]["attached"], true);
}

TEST(GridJson, TextIsPrettyAndDeterministic) {
  const std::string a = io::gridJsonText(iotest::sampleAssets());
  EXPECT_EQ(a, io::gridJsonText(iotest::sampleAssets()));
  EXPECT_EQ(a.rfind("{\n  \"format\": \"climbcover-grid\",\n  \"version\": 1,", 0), 0u) << a.substr(0, 80);
  EXPECT_EQ(a.back(), '\n');
}

TEST(GridJson, DoublesAndGeometryReadBackExactly) {
  io::AssetsFile a = iotest::sampleAssets(37, 5);
  a.grid.geometry.dtheta = 2 * M_PI / 37;  // no short decimal form
  a.grid.geometry.theta_min = -M_PI + 1e-7 / 3;
  a.grid.geometry.z_min = -0.1 - 0.2;  // 0.30000000000000004
  const io::GridHeader h = io::parseGridJson(io::gridJsonText(a), kFile);
  EXPECT_TRUE(h.geometry == a.grid.geometry);
  EXPECT_EQ(h.geometry.z_min, -0.1 - 0.2);
  EXPECT_TRUE(h.labels == a.grid.labels);
  EXPECT_EQ(h.source, a.source);
  EXPECT_EQ(h.history, a.history);
}

TEST(GridJson, FrameReconstructsWithin1e15AndRewritesIdentically) {
  // Many random frames: CylFrame's normalisation rounds differently each
  // time. "up" at least 30 degrees from the axis (prepare's default is
  // perpendicular): a frame built from a nearly parallel pair is itself off
  // orthogonal by more than 1e-15, which no reconstruction can reproduce.
  std::mt19937 rng(7);
  std::normal_distribution<double> nd;
  for (int k = 0; k < 300; ++k) {
    io::AssetsFile a = iotest::sampleAssets(8, 3);
    Eigen::Vector3d axis, up;
    do {
      axis = {nd(rng), nd(rng), nd(rng)};
      up = {nd(rng), nd(rng), nd(rng)};
    } while (axis.normalized().cross(up.normalized()).norm() < 0.5);
    a.grid.frame = CylFrame({nd(rng) * 10, nd(rng), nd(rng)}, axis, up);
    const std::string first = io::gridJsonText(a);
    const io::GridHeader h = io::parseGridJson(first, kFile);
    EXPECT_EQ(h.frame.origin(), a.grid.frame.origin());
    EXPECT_LE((h.frame.ex() - a.grid.frame.ex()).norm(), 1e-15);
    EXPECT_LE((h.frame.ey() - a.grid.frame.ey()).norm(), 1e-15);
    EXPECT_LE((h.frame.ez() - a.grid.frame.ez()).norm(), 1e-15);
    // "up" is the frame's ey and "axis" its ez, as written.
    EXPECT_EQ(h.stored_frame.up, a.grid.frame.ey());
    EXPECT_EQ(h.stored_frame.axis, a.grid.frame.ez());
    io::AssetsFile b = a;
    b.grid.frame = h.frame;
    b.stored_frame = h.stored_frame;
    ASSERT_EQ(io::gridJsonText(b), first) << "frame " << k;
  }
}

TEST(GridJson, StoredFrameIsIgnoredWhenTheFrameChanged) {
  io::AssetsFile a = iotest::sampleAssets(8, 3);
  a.stored_frame = io::StoredFrame{{1, 0, 0}, {0, 0, 1}};  // does not rebuild a.grid.frame
  const io::GridHeader h = io::parseGridJson(io::gridJsonText(a), kFile);
  EXPECT_LE((h.frame.ez() - a.grid.frame.ez()).norm(), 1e-15);
}

TEST(GridJson, AttachedDefaultsFromTheBuiltInTable) {
  json j = sampleJson();
  for (auto& l : j["labels"]) l.erase("attached");  // the first draft had no "attached"
  j["labels"].erase(9);
  const io::GridHeader h = io::parseGridJson(j.dump(), kFile);
  EXPECT_TRUE(h.labels.find(label::kWing)->attached);
  EXPECT_FALSE(h.labels.find(label::kFuselage)->attached);
}

TEST(GridJsonRefuses, InvalidJsonAndNonObjects) {
  expectInputError([] { io::parseGridJson("{\"format\": ", kFile); }, {kFile, "invalid JSON"});
  expectInputError([] { io::parseGridJson("", kFile); }, {kFile, "invalid JSON"});
  expectInputError([] { io::parseGridJson("\xff\xfe garbage", kFile); }, {kFile, "invalid JSON"});
  expectInputError([] { io::parseGridJson("[1, 2]", kFile); }, {kFile, "JSON object"});
  // An overflowing number is not finite: nlohmann refuses it while parsing.
  std::string text = sampleJson().dump();
  text.replace(text.find("\"dz\":0.24"), 9, "\"dz\":1e400");
  expectInputError([&] { io::parseGridJson(text, kFile); }, {kFile, "1e400"});
}

TEST(GridJsonRefuses, WrongFormatAndUnknownVersion) {
  json j = sampleJson();
  j["format"] = "climbcover-plan";
  refused(j, {"\"format\"", "climbcover-plan"});
  j = sampleJson();
  j.erase("format");
  refused(j, {"\"format\"", "missing"});
  j = sampleJson();
  j["version"] = 2;
  refused(j, {"\"version\"", "2 is unknown"});
  j["version"] = "1";
  refused(j, {"\"version\"", "integer"});
}

TEST(GridJsonRefuses, MissingKeysAndWrongTypes) {
  for (const char* key : {"i_max", "j_max", "dtheta", "dz", "theta_min", "z_min", "frame", "labels", "layers"}) {
    json j = sampleJson();
    j.erase(key);
    refused(j, {std::string("\"") + key + "\"", "missing"});
  }
  json j = sampleJson();
  j["dz"] = "0.24";
  refused(j, {"\"dz\"", "number"});
  j = sampleJson();
  j["i_max"] = 40.0;
  refused(j, {"\"i_max\"", "positive integer"});
  j = sampleJson();
  j["frame"]["origin"] = {1, 2};
  refused(j, {"\"frame\".\"origin\"", "3 numbers"});
  j = sampleJson();
  j["frame"]["up"][1] = nullptr;
  refused(j, {"\"frame\".\"up\"[1]", "number"});
  j = sampleJson();
  j["layers"]["radius"] = 3;
  refused(j, {"\"layers\".\"radius\"", "string"});
  j = sampleJson();
  j["layers"]["normals"] = "../elsewhere.tiff";
  refused(j, {"\"layers\".\"normals\"", "file name"});
  j = sampleJson();
  j["source"] = "prepare";
  refused(j, {"\"source\"", "object"});
  j = sampleJson();
  j["history"] = json::object();
  refused(j, {"\"history\"", "array"});
  j = sampleJson();
  j["labels"][2]["traversable"] = 1;
  refused(j, {"\"labels\"[2].\"traversable\"", "true or false"});
}

TEST(GridJsonRefuses, BadSizes) {
  for (json v : {json(-40), json(0), json(3000000000LL), json("40")}) {
    json j = sampleJson();
    j["i_max"] = v;
    refused(j, {"\"i_max\""});
  }
  json j = sampleJson();
  j["dz"] = 0;
  refused(j, {"\"dz\"", "positive"});
  j = sampleJson();
  j["dtheta"] = -0.1;
  refused(j, {"\"dtheta\"", "positive"});
  j = sampleJson();
  j["dtheta"] = 2 * M_PI / 40 * (1 + 1e-6);  // rows no longer close the circle
  refused(j, {"\"i_max\" * \"dtheta\"", "2 pi"});
  j = sampleJson();
  j["z_min"] = 1e300;
  refused(j, {"\"z_min\""});
  j = sampleJson();
  j["theta_min"] = 100.0;
  refused(j, {"\"theta_min\""});
}

TEST(GridJsonRefuses, AbsurdCellCountBeforeAllocating) {
  json j = sampleJson();
  j["i_max"] = 1000000000;  // 10^9 x 10^9 cells: must fail at once, not allocate
  j["j_max"] = 1000000000;
  j["dtheta"] = 2 * M_PI / 1e9;
  const auto t0 = std::chrono::steady_clock::now();
  refused(j, {"\"i_max\" x \"j_max\"", "1000000000000000000 cells", "--max-cells"});
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(1));
  io::AssetLimits small;
  small.max_cells = 999;  // the sample has 1000 cells
  refused(sampleJson(), {"exceeds the limit of 999"}, small);
}

TEST(GridJsonRefuses, BadFrames) {
  json j = sampleJson();
  j["frame"]["axis"] = {0, 0, 0};
  refused(j, {"\"frame\"", "zero"});
  j = sampleJson();
  j["frame"]["up"] = j["frame"]["axis"];
  refused(j, {"\"frame\"", "parallel"});
  j = sampleJson();
  j["frame"]["axis"] = {1e308, 1e308, 0};
  refused(j, {"\"frame\""});
}

TEST(GridJsonRefuses, BadLabels) {
  json j = sampleJson();
  j["labels"][9]["id"] = 2;
  refused(j, {"\"labels\"[9]", "id 2"});
  j = sampleJson();
  j["labels"][9]["name"] = "Fuselage";
  refused(j, {"\"labels\"[9]", "name 'fuselage'"});
  j = sampleJson();
  j["labels"][9]["color"] = {0, 0, 255};
  refused(j, {"\"labels\"[9]", "colour"});
  j = sampleJson();
  j["labels"][9]["color"] = {0, 0, 256};
  refused(j, {"\"labels\"[9].\"color\"[2]", "0 to 255"});
  j = sampleJson();
  j["labels"][9]["color"] = {1, 2};
  refused(j, {"\"labels\"[9].\"color\"", "[r, g, b]"});
  j = sampleJson();
  j["labels"][9].erase("name");
  refused(j, {"\"labels\"[9].\"name\"", "missing"});
  j = sampleJson();
  j["labels"][9]["id"] = 300;
  refused(j, {"\"labels\"[9].\"id\"", "0 to 255"});
  j = sampleJson();
  j["labels"][2]["traversable"] = false;  // built-in fuselage is traversable
  refused(j, {"\"labels\"[2]", "built-in label 2 'fuselage'"});
  j = sampleJson();
  j["labels"].erase(2);  // fuselage not listed: a new label still may not take its colour
  j["labels"][8]["color"] = {0, 0, 255};
  refused(j, {"\"labels\"", "same colour as 'fuselage'"});
  j = sampleJson();
  j["labels"][9]["name"] = "bad name!";
  refused(j, {"letters, digits"});
}

TEST(GridJsonRefuses, DeepNesting) {
  json j = sampleJson();
  std::string text = j.dump();
  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  text.replace(text.find("\"history\":[]"), 12, "\"history\":" + deep);
  expectInputError([&] { io::parseGridJson(text, kFile); }, {kFile, "nested deeper"});
}
