// Label image round trip (issue 5): export, paint, import. Every refusal must
// leave the assets folder byte-identical and name the image file.
#include <gtest/gtest.h>

#include <map>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "climbcover/io/label_image.hpp"
#include "io_test_util.hpp"
#include "labels_cmd.hpp"

namespace fs = std::filesystem;
using namespace climbcover;
using iotest::expectInputError;
using iotest::TempDir;
using iotest::bytesOf;
using iotest::sameBits;

namespace {


// A written sample folder plus its exported image at `scale`.
struct Fixture {
  TempDir t;
  fs::path assets = t / "assets", image = t / "edit" / "labels.png";
  io::AssetsFile a = iotest::sampleAssets();
  std::map<std::string, std::string> before;
  explicit Fixture(int scale = 1) {
    io::writeAssets(assets, a);
    fs::create_directories(image.parent_path());
    io::exportLabelImage(a.grid, image, scale);
    before = bytesOf(assets);
  }
  cv::Mat read() const { return cv::imread(image.string(), cv::IMREAD_UNCHANGED); }
  void write(const cv::Mat& m) const { ASSERT_TRUE(cv::imwrite(image.string(), m)); }
  void expectUnchanged() const { EXPECT_EQ(bytesOf(assets), before); }
  io::ImportResult import(bool snap = false) const { return io::importLabelImage(assets, image, snap); }
};

const cv::Vec3b kHatchBgr(0, 255, 0), kWindowBgr(255, 0, 255);

}  // namespace

TEST(LabelImage, ExportWritesImagePaletteAndLegend) {
  Fixture f;
  EXPECT_EQ(io::readFile(f.image), f.before.at("labels.png"));  // scale 1 is labels.png itself
  const std::string gpl = io::readFile(f.t / "edit" / "labels.gpl");
  EXPECT_EQ(gpl.rfind("GIMP Palette\nName: climbcover labels\nColumns: ", 0), 0u) << gpl;
  EXPECT_NE(gpl.find("  0 255   0\thatch\n"), std::string::npos) << gpl;
  EXPECT_NE(gpl.find("200 120  40\tpylon\n"), std::string::npos) << gpl;
  const cv::Mat legend = cv::imread((f.t / "edit" / "labels-legend.png").string(), cv::IMREAD_COLOR);
  ASSERT_FALSE(legend.empty());
  EXPECT_EQ(legend.rows, 8 * 2 + 28 * (int(f.a.grid.labels.all().size()) + 1));
  // Each swatch is there in its label's exact colour, and there is text.
  std::size_t green = 0, dark = 0;
  for (int r = 0; r < legend.rows; ++r)
    for (int c = 0; c < legend.cols; ++c) {
      const cv::Vec3b p = legend.at<cv::Vec3b>(r, c);
      green += p == kHatchBgr;
      dark += p[0] < 80 && p[1] < 80 && p[2] < 80 && c > 60;
    }
  EXPECT_GT(green, 500u);
  EXPECT_GT(dark, 500u);
}

TEST(LabelImage, ExportThenImportWithoutEditChangesNoByte) {
  for (int scale : {1, 3}) {
    Fixture f(scale);
    const io::ImportResult r = f.import();
    EXPECT_FALSE(r.written);
    EXPECT_EQ(r.changed, 0u);
    EXPECT_EQ(r.scale, scale);
    f.expectUnchanged();
  }
}

TEST(LabelImage, EditChangesExactlyTheEditedCellsAndRecordsThem) {
  Fixture f;
  io::writeFile(f.assets / "cloud.pcd", "extra file from prepare");
  // Whatever else the user keeps in the folder survives the rewrite too.
  fs::create_directories(f.assets / "edits");
  io::writeFile(f.assets / "edits" / "door.png", "the user's");
  cv::Mat m = f.read();
  for (int i = 5; i <= 6; ++i)
    for (int j = 5; j <= 7; ++j) m.at<cv::Vec3b>(i, j) = kHatchBgr;  // fuselage -> hatch
  m.at<cv::Vec3b>(20, 6) = kWindowBgr;
  f.write(m);
  const io::ImportResult r = f.import();
  EXPECT_TRUE(r.written);
  EXPECT_EQ(r.changed, 7u);
  EXPECT_EQ(r.per_label, (std::map<std::string, std::size_t>{{"hatch", 6}, {"window", 1}}));

  const io::AssetsFile b = io::readAssets(f.assets);
  const GridGeometry& g = b.grid.geometry;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      LabelId want = f.a.grid.label[g.index(i, j)];
      if (i >= 5 && i <= 6 && j >= 5 && j <= 7) want = label::kHatch;
      if (i == 20 && j == 6) want = label::kWindow;
      ASSERT_EQ(b.grid.label[g.index(i, j)], want) << i << "," << j;
    }
  const auto after = bytesOf(f.assets);
  EXPECT_EQ(after.at("radius.tiff"), f.before.at("radius.tiff"));
  EXPECT_EQ(after.at("normals.tiff"), f.before.at("normals.tiff"));
  EXPECT_EQ(after.at("cloud.pcd"), "extra file from prepare");
  EXPECT_EQ(io::readFile(f.assets / "edits" / "door.png"), "the user's");
  ASSERT_EQ(b.history.size(), 1u);
  const auto& h = b.history[0];
  EXPECT_EQ(h["action"], "import-labels");
  EXPECT_EQ(h["input"], f.image.string());
  EXPECT_EQ(h["sha256"], io::sha256Hex(io::readFile(f.image)));
  EXPECT_EQ(h["changed"], (nlohmann::json{{"hatch", 6}, {"window", 1}}));
  // Importing the same image again changes nothing and writes nothing.
  const auto once = bytesOf(f.assets);
  EXPECT_FALSE(f.import().written);
  EXPECT_EQ(bytesOf(f.assets), once);
}

TEST(LabelImage, ScaledEditRoundTrips) {
  Fixture f(4);
  cv::Mat m = f.read();
  ASSERT_EQ(m.cols, 25 * 4);
  ASSERT_EQ(m.rows, 40 * 4);
  m(cv::Rect(5 * 4, 7 * 4, 4, 4)).setTo(cv::Scalar(0, 255, 0));  // cell (row 7, column 5)
  f.write(m);
  const io::ImportResult r = f.import();
  EXPECT_EQ(r.scale, 4);
  EXPECT_EQ(r.changed, 1u);
  EXPECT_EQ(io::readAssets(f.assets).grid.label[f.a.grid.geometry.index(7, 5)], label::kHatch);
}

TEST(LabelImage, MixedBlockIsRefused) {
  Fixture f(2);
  cv::Mat m = f.read();
  m.at<cv::Vec3b>(7 * 2 + 1, 5 * 2) = kHatchBgr;  // one pixel of cell (7, 5)'s block
  f.write(m);
  expectInputError([&] { f.import(); }, {f.image.string(), "cell (row 7, column 5)", "rows 14-15, columns 10-11",
                                         "mixes colours"});
  f.expectUnchanged();
  // --snap (meant for anti-aliased edges) lets a mixed block take its most
  // common colour: 3 of its 4 pixels hatch -> hatch.
  m.at<cv::Vec3b>(7 * 2, 5 * 2) = kHatchBgr;
  m.at<cv::Vec3b>(7 * 2 + 1, 5 * 2 + 1) = kHatchBgr;
  f.write(m);
  const io::ImportResult r = f.import(true);
  EXPECT_EQ(r.majority, 1u);
  EXPECT_EQ(r.snapped, 0u);
  EXPECT_EQ(r.per_label, (std::map<std::string, std::size_t>{{"hatch", 1}}));
  EXPECT_EQ(io::readAssets(f.assets).grid.label[f.a.grid.geometry.index(7, 5)], label::kHatch);
}

TEST(LabelImage, UnknownColoursAreRefusedWithCountAndFirstOffenders) {
  Fixture f;
  cv::Mat m = f.read();
  for (int j = 3; j < 8; ++j) m.at<cv::Vec3b>(2, j) = cv::Vec3b(3, 2, 1);  // RGB (1, 2, 3)
  f.write(m);
  expectInputError([&] { f.import(); }, {f.image.string(), "5 pixels have a colour that is no label's",
                                         "(row 2, column 3) RGB (1, 2, 3), (row 2, column 4)", "--snap"});
  f.expectUnchanged();
}

TEST(LabelImage, SnapMovesUnknownColoursToTheNearestLabel) {
  Fixture f;
  cv::Mat m = f.read();
  for (int j = 3; j < 7; ++j) m.at<cv::Vec3b>(2, j) = cv::Vec3b(5, 240, 10);  // nearly hatch green
  f.write(m);
  const io::ImportResult r = f.import(true);
  EXPECT_EQ(r.snapped, 4u);
  EXPECT_EQ(r.changed, 4u);
  EXPECT_EQ(r.per_label, (std::map<std::string, std::size_t>{{"hatch", 4}}));
  const io::AssetsFile b = io::readAssets(f.assets);
  for (int j = 3; j < 7; ++j) EXPECT_EQ(b.grid.label[b.grid.geometry.index(2, j)], label::kHatch);
}

TEST(LabelImage, TransparentPixelsKeepTheirLabel) {
  Fixture f;
  cv::Mat m(40, 25, CV_8UC4, cv::Scalar(0, 0, 0, 0));  // an empty layer: alpha 0 everywhere
  m.at<cv::Vec4b>(9, 9) = cv::Vec4b(0, 255, 0, 255);
  m.at<cv::Vec4b>(9, 10) = cv::Vec4b(0, 255, 0, 128);  // half-transparent brush edge: still paint
  f.write(m);
  const io::ImportResult r = f.import();
  EXPECT_EQ(r.changed, 2u);
  EXPECT_EQ(r.transparent, 40u * 25u - 2u);
  const io::AssetsFile b = io::readAssets(f.assets);
  for (std::size_t k = 0; k < b.grid.label.size(); ++k) {
    const CellIndex c = b.grid.geometry.cell(k);
    const bool painted = c.i == 9 && (c.j == 9 || c.j == 10);
    ASSERT_EQ(b.grid.label[k], painted ? label::kHatch : f.a.grid.label[k]) << c.i << "," << c.j;
  }
}

TEST(LabelImage, GreyPngIsReadAsGreyRgb) {
  Fixture f;
  cv::Mat m(40, 25, CV_8UC1, cv::Scalar(0));  // grey 0 = empty (0, 0, 0)
  m(cv::Rect(2, 2, 3, 3)).setTo(128);          // grey 128 = engine (128, 128, 128)
  f.write(m);
  f.import();
  const io::AssetsFile b = io::readAssets(f.assets);
  EXPECT_EQ(b.grid.label[b.grid.geometry.index(3, 3)], label::kEngine);
  EXPECT_EQ(b.grid.label[b.grid.geometry.index(10, 10)], label::kEmpty);
  // Grey + alpha, all alpha 0 (hand-made: OpenCV cannot write it): no change.
  const auto now = bytesOf(f.assets);
  io::writeFile(f.image, iotest::handPng(25, 40, 8, 4, 50, 0));
  const io::ImportResult r = f.import();
  EXPECT_FALSE(r.written);
  EXPECT_EQ(r.transparent, 40u * 25u);
  EXPECT_EQ(bytesOf(f.assets), now);
}

TEST(LabelImage, PalettePngIsExpandedToRgb) {
  // Palette: index 0 hatch green, index 1 fuselage blue.
  const std::string plte = iotest::chunk("PLTE", std::string("\x00\xff\x00\x00\x00\xff", 6));
  Fixture f;
  io::writeFile(f.image, iotest::handPng(25, 40, 8, 3, 25, 0, plte));
  const io::ImportResult r = f.import();
  EXPECT_EQ(r.changed, 40u * 25u);  // the sample has no hatch cell
  const io::AssetsFile b = io::readAssets(f.assets);
  for (LabelId l : b.grid.label) ASSERT_EQ(l, label::kHatch);

  // All fuselage (traversable) also covers cells without surface: refused.
  Fixture g;
  io::writeFile(g.image, iotest::handPng(25, 40, 8, 3, 25, 1, plte));
  expectInputError([&] { g.import(); }, {g.image.string(), "traversable label where there is no surface",
                                         "cell (row 0, column 0)", "'fuselage'"});
  g.expectUnchanged();
}

TEST(LabelImage, SixteenBitPngOnlyWhenExactlyEightBitValues) {
  Fixture f;
  cv::Mat wide;
  f.read().convertTo(wide, CV_16UC3, 257.0);
  f.write(wide);
  EXPECT_FALSE(f.import().written);  // same colours, just stored at 16 bits
  f.expectUnchanged();
  wide.at<cv::Vec<std::uint16_t, 3>>(4, 6)[1] = 1000;
  f.write(wide);
  expectInputError([&] { f.import(); }, {f.image.string(), "16-bit", "1000", "(row 4, column 6)"});
  f.expectUnchanged();
}

TEST(LabelImage, TruncatedOrWrongSizeIsRefused) {
  Fixture f;
  const std::string png = io::readFile(f.image);
  io::writeFile(f.image, png.substr(0, png.size() / 2));
  expectInputError([&] { f.import(); }, {f.image.string()});
  f.expectUnchanged();
  f.write(cv::Mat(40, 26, CV_8UC3, cv::Scalar(0, 0, 0)));
  expectInputError([&] { f.import(); }, {f.image.string(), "26 x 40", "25 x 40"});
  f.write(cv::Mat(80, 75, CV_8UC3, cv::Scalar(0, 0, 0)));  // x3 wide, x2 high
  expectInputError([&] { f.import(); }, {f.image.string(), "same integer multiple"});
  f.expectUnchanged();
}

// --- the CLI, driven through CLI11 as main.cpp does ---------------------------

namespace {
void runLabels(std::vector<std::string> args) {
  CLI::App app{"test", "climbcover"};
  app.require_subcommand(1);
  cli::Output out;
  out.quiet = true;
  cli::addLabels(app, out);
  args.insert(args.begin(), "labels");
  std::reverse(args.begin(), args.end());  // CLI11 parses a reversed vector
  app.parse(args);
}
}  // namespace

TEST(LabelsCommand, ExportImportAndRefusalNamingTheFile) {
  Fixture f;
  const fs::path out = f.t / "cli" / "l.png";  // its folder does not exist yet: export creates it
  runLabels({"export", f.assets.string(), "-o", out.string(), "--scale", "2"});
  EXPECT_TRUE(fs::exists(f.t / "cli" / "l.gpl"));
  EXPECT_TRUE(fs::exists(f.t / "cli" / "l-legend.png"));
  EXPECT_EQ(cv::imread(out.string()).cols, 50);
  runLabels({"import", f.assets.string(), out.string()});
  f.expectUnchanged();
  io::writeFile(out, "not a png");
  expectInputError([&] { runLabels({"import", f.assets.string(), out.string(), "--snap"}); }, {out.string()});
  f.expectUnchanged();
  EXPECT_THROW(runLabels({"export", f.assets.string(), "-o", out.string(), "--scale", "0"}), CLI::ValidationError);
}
