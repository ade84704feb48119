// The assets folder: byte-identical output, exact round trip, atomic
// replacement, and every refusal naming the file (issue 7's grid-assets list).
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thread>

#include "io_test_util.hpp"

namespace fs = std::filesystem;
using namespace climbcover;
using iotest::expectInputError;
using iotest::TempDir;
using iotest::bytesOf;
using iotest::sameBits;

namespace {
const char* kFiles[] = {"grid.json", "labels.png", "radius.tiff", "normals.tiff"};


std::string tiff(const cv::Mat& m) {
  std::vector<uchar> buf;
  cv::imencode(".tiff", m, buf, {cv::IMWRITE_TIFF_COMPRESSION, 5});
  return std::string(buf.begin(), buf.end());
}

// A written sample folder whose file `name` is then replaced by `bytes`.
void expectFolderRefused(const std::string& name, const std::string& bytes, std::vector<std::string> what) {
  TempDir t;
  io::writeAssets(t / "assets", iotest::sampleAssets());
  io::writeFile(t / "assets" / name, bytes);
  what.insert(what.begin(), (t / "assets" / name).string());
  expectInputError([&] { io::readAssets(t / "assets"); }, what);
}
}  // namespace

TEST(Assets, WritesTheFourFilesAndNothingElse) {
  TempDir t;
  io::writeAssets(t / "assets", iotest::sampleAssets());
  std::vector<std::string> names;
  for (const auto& [name, bytes] : bytesOf(t / "assets")) names.push_back(name);
  EXPECT_EQ(names, (std::vector<std::string>{"grid.json", "labels.png", "normals.tiff", "radius.tiff"}));
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(t.path())) ++entries;
  EXPECT_EQ(entries, 1u);  // no temporary folder left beside it
}

TEST(Assets, RoundTripIsExact) {
  TempDir t;
  const io::AssetsFile a = iotest::sampleAssets();
  io::writeAssets(t / "assets", a);
  const io::AssetsFile b = io::readAssets(t / "assets");
  EXPECT_TRUE(b.grid.geometry == a.grid.geometry);
  EXPECT_TRUE(b.grid.labels == a.grid.labels);
  EXPECT_EQ(b.grid.label, a.grid.label);
  EXPECT_TRUE(sameBits(b.grid.radius, a.grid.radius));  // NaN cells included
  EXPECT_TRUE(sameBits(b.grid.normal, a.grid.normal));
  EXPECT_EQ(b.grid.frame.origin(), a.grid.frame.origin());
  EXPECT_LE((b.grid.frame.ex() - a.grid.frame.ex()).norm(), 1e-15);
  EXPECT_LE((b.grid.frame.ey() - a.grid.frame.ey()).norm(), 1e-15);
  EXPECT_LE((b.grid.frame.ez() - a.grid.frame.ez()).norm(), 1e-15);
  EXPECT_EQ(b.source, a.source);
  EXPECT_EQ(b.history, a.history);
  // 3D points agree to far below a micrometre.
  EXPECT_LE((b.grid.point(7, 9) - a.grid.point(7, 9)).norm(), 1e-12);
}

TEST(Assets, SameInputGivesSameBytesEvenSecondsApart) {
  TempDir t;
  const io::AssetsFile a = iotest::sampleAssets();
  io::writeAssets(t / "one", a);
  std::this_thread::sleep_for(std::chrono::milliseconds(1100));  // a timestamp would show
  io::writeAssets(t / "two", a);
  EXPECT_EQ(bytesOf(t / "one"), bytesOf(t / "two"));
}

TEST(Assets, WriteReadWriteGivesSameBytes) {
  TempDir t;
  io::AssetsFile a = iotest::sampleAssets();
  a.history.push_back({{"action", "import-labels"}, {"input", "edited.png"}, {"sha256", io::sha256Hex("x")}});
  io::writeAssets(t / "one", a);
  io::writeAssets(t / "two", io::readAssets(t / "one"));
  io::writeAssets(t / "three", io::readAssets(t / "two"));
  EXPECT_EQ(bytesOf(t / "one"), bytesOf(t / "two"));
  EXPECT_EQ(bytesOf(t / "two"), bytesOf(t / "three"));
}

TEST(Assets, ReplacingAnExistingFolderIsAllOrNothing) {
  TempDir t;
  io::writeAssets(t / "assets", iotest::sampleAssets());
  const auto before = bytesOf(t / "assets");
  io::AssetsFile bad = iotest::sampleAssets(20, 10);
  bad.grid.radius[33] = INFINITY;  // a caller bug: refused before anything is written
  EXPECT_THROW(io::writeAssets(t / "assets", bad), std::invalid_argument);
  EXPECT_EQ(bytesOf(t / "assets"), before);
  io::writeAssets(t / "assets", iotest::sampleAssets(20, 10));
  EXPECT_EQ(io::readAssets(t / "assets").grid.geometry.i_max, 20);
}

TEST(Assets, ExtraFilesGoIntoTheSameAtomicFolder) {
  TempDir t;
  io::writeAssets(t / "assets", iotest::sampleAssets(), [](const fs::path& tmp) { io::writeFile(tmp / "cloud.pcd", "pcd"); });
  EXPECT_EQ(io::readFile(t / "assets" / "cloud.pcd"), "pcd");
  EXPECT_NO_THROW(io::readAssets(t / "assets"));  // the reader ignores files it does not know
  const auto before = bytesOf(t / "assets");
  // The extra writer fails (disk full while writing the cloud): the old folder stays whole.
  EXPECT_THROW(io::writeAssets(t / "assets", iotest::sampleAssets(20, 10),
                               [](const fs::path&) { throw InputError("cloud.pcd", "write failed"); }),
               InputError);
  EXPECT_EQ(bytesOf(t / "assets"), before);
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(t.path())) ++entries;
  EXPECT_EQ(entries, 1u);  // and no temporary folder is left
}

TEST(Assets, WriteRefusesInvalidAssetsAsCallerBugs) {
  TempDir t;
  io::AssetsFile a = iotest::sampleAssets();
  a.grid.geometry.dtheta *= 1.01;
  EXPECT_THROW(io::writeAssets(t / "x", a), std::invalid_argument);
  a = iotest::sampleAssets();
  a.grid.radius.pop_back();
  EXPECT_THROW(io::writeAssets(t / "x", a), std::invalid_argument);
  a = iotest::sampleAssets();
  a.source = nlohmann::json::array();
  EXPECT_THROW(io::writeAssets(t / "x", a), std::invalid_argument);
  EXPECT_FALSE(fs::exists(t / "x"));
}

TEST(AssetsRefuses, MissingFolderOrFiles) {
  TempDir t;
  expectInputError([&] { io::readAssets(t / "nowhere"); }, {(t / "nowhere").string(), "no such"});
  io::writeFile(t / "file", "x");
  expectInputError([&] { io::readAssets(t / "file"); }, {(t / "file").string(), "not a folder"});
  fs::create_directory(t / "empty");
  expectInputError([&] { io::readAssets(t / "empty"); }, {(t / "empty" / "grid.json").string(), "missing"});
  for (const char* name : kFiles) {
    TempDir u;
    io::writeAssets(u / "assets", iotest::sampleAssets());
    fs::remove(u / "assets" / name);
    expectInputError([&] { io::readAssets(u / "assets"); }, {(u / "assets" / name).string()});
  }
}

TEST(AssetsRefuses, EmptyOrGarbageFiles) {
  for (const char* name : kFiles) {
    expectFolderRefused(name, "", {});
    expectFolderRefused(name, "\x89PNG garbage II*\0 {", {});
  }
}

TEST(AssetsRefuses, GridJsonErrorsNameTheFileAndField) {
  TempDir t;
  io::writeAssets(t / "assets", iotest::sampleAssets());
  auto j = nlohmann::json::parse(io::readFile(t / "assets" / "grid.json"));
  j["i_max"] = -4;
  io::writeFile(t / "assets" / "grid.json", j.dump());
  expectInputError([&] { io::readAssets(t / "assets"); },
                   {(t / "assets" / "grid.json").string() + ": \"i_max\" must be a positive integer"});
}

TEST(AssetsRefuses, MaxCellsLimitBeforeReadingLayers) {
  TempDir t;
  io::writeAssets(t / "assets", iotest::sampleAssets());
  fs::remove(t / "assets" / "labels.png");  // never reached: the limit comes first
  io::AssetLimits limits;
  limits.max_cells = 100;
  expectInputError([&] { io::readAssets(t / "assets", limits); }, {"grid.json", "--max-cells"});
}

TEST(AssetsRefuses, LayersOfWrongSizeDepthOrChannels) {
  expectFolderRefused("radius.tiff", tiff(cv::Mat(40, 24, CV_32FC1, cv::Scalar(2))), {"expected 25 columns x 40 rows"});
  expectFolderRefused("radius.tiff", tiff(cv::Mat(40, 25, CV_32FC3, cv::Scalar(2))), {"expected 1"});
  expectFolderRefused("normals.tiff", tiff(cv::Mat(40, 25, CV_32FC1, cv::Scalar(1))), {"expected 3"});
  expectFolderRefused("normals.tiff", tiff(cv::Mat(40, 25, CV_16UC3)), {"32-bit float"});
  std::vector<uchar> png;
  cv::imencode(".png", cv::Mat(41, 25, CV_8UC3, cv::Scalar(255, 0, 0)), png);
  expectFolderRefused("labels.png", std::string(png.begin(), png.end()), {"expected 25 columns x 40 rows"});
}

TEST(AssetsRefuses, BadLayerValues) {
  TempDir t;
  const io::AssetsFile a = iotest::sampleAssets();
  io::writeAssets(t / "assets", a);
  const std::string rad = (t / "assets" / "radius.tiff").string();
  const std::string nrm = (t / "assets" / "normals.tiff").string();
  const std::string lab = (t / "assets" / "labels.png").string();
  std::vector<float> r = a.grid.radius;
  r[a.grid.geometry.index(2, 3)] = INFINITY;
  io::writeFile(rad, tiff(cv::Mat(40, 25, CV_32FC1, r.data())));
  expectInputError([&] { io::readAssets(t / "assets"); }, {rad, "infinite", "(row 2, column 3)"});
  io::writeFile(rad, tiff(cv::Mat(40, 25, CV_32FC1, const_cast<float*>(a.grid.radius.data()))));
  std::vector<float> n = a.grid.normal;
  n[3 * a.grid.geometry.index(4, 5)] = NAN;
  io::writeFile(nrm, tiff(cv::Mat(40, 25, CV_32FC3, n.data())));
  expectInputError([&] { io::readAssets(t / "assets"); }, {nrm, "not finite", "(row 4, column 5)"});
  io::writeFile(nrm, tiff(cv::Mat(40, 25, CV_32FC3, const_cast<float*>(a.grid.normal.data()))));
  cv::Mat m = cv::imread(lab, cv::IMREAD_UNCHANGED);
  m.at<cv::Vec3b>(6, 1) = cv::Vec3b(9, 9, 9);
  cv::imwrite(lab, m);
  expectInputError([&] { io::readAssets(t / "assets"); }, {lab, "1 pixel has", "(row 6, column 1)", "(9, 9, 9)"});
}

TEST(AssetsRefuses, RandomCorruptionNeverCrashes) {
  // Bit flips, truncations and splices of every file: readAssets either
  // succeeds (a harmless change) or throws InputError, nothing else.
  TempDir t;
  io::writeAssets(t / "clean", iotest::sampleAssets());
  const auto clean = bytesOf(t / "clean");
  std::mt19937 rng(11);
  int refused = 0, accepted = 0;
  ::testing::internal::CaptureStderr();  // codecs must not print: the CLI promises one line
  for (int round = 0; round < 400; ++round) {
    const std::string name = kFiles[round % 4];
    std::string bytes = clean.at(name);
    switch (rng() % 3) {
      case 0: for (int k = 0; k < 1 + int(rng() % 4); ++k) bytes[rng() % bytes.size()] ^= char(1 << (rng() % 8)); break;
      case 1: bytes.resize(rng() % bytes.size()); break;
      default: bytes.insert(rng() % bytes.size(), std::string(1 + rng() % 16, char(rng()))); break;
    }
    fs::remove_all(t / "dirty");
    fs::copy(t / "clean", t / "dirty");
    std::ofstream(t / "dirty" / name, std::ios::binary | std::ios::trunc) << bytes;  // no fsync: 400 rounds
    try {
      io::readAssets(t / "dirty");
      ++accepted;
    } catch (const InputError& e) {
      ++refused;
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
      EXPECT_NE(std::string(e.what()).find(name), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
  EXPECT_GT(refused, 300);
  RecordProperty("accepted", accepted);
}
