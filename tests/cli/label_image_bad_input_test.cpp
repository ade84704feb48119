// decodeLabelImage as a user meets it through `climbcover labels import`
// (issue 7, label images): a refused image gives exit 2 and one line naming
// the image, and the assets folder stays byte for byte as it was. Grey,
// palette, 16-bit and alpha PNGs are read by the rules of label_image.hpp:
// refused only when their colours are not labels'.
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "../io/io_test_util.hpp"
#include "bad_input.hpp"

namespace fs = std::filesystem;
using namespace climbcover::clitest;
namespace iotest = climbcover::iotest;

namespace {

struct Folder {
  Scratch s;
  fs::path assets = s / "assets", image = s / "edit.png";
  int rows = 0, cols = 0;
  std::vector<std::pair<std::string, std::string>> before;
  Folder() {
    const fs::path mesh = s.file("cyl.obj", cylinderObj("fuselage"));
    const CliResult r = runCli({"prepare", mesh.string(), "--dz", "0.5", "-q", "-o", assets.string()}, s / "c");
    EXPECT_EQ(r.status, 0) << r.err;
    const nlohmann::json g = nlohmann::json::parse(slurp(assets / "grid.json"));
    rows = g["i_max"];
    cols = g["j_max"];
    before = snapshot(assets);
  }
  void write(const std::string& bytes) const { std::ofstream(image, std::ios::binary) << bytes; }
  void write(const cv::Mat& m) const {
    std::vector<unsigned char> buf;
    ASSERT_TRUE(cv::imencode(".png", m, buf));
    write(std::string(buf.begin(), buf.end()));
  }
  void expectRefusedUnchanged(const std::vector<std::string>& fragments) const {
    std::vector<std::string> want{image.string()};
    want.insert(want.end(), fragments.begin(), fragments.end());
    expectRefused(s, {"labels", "import", assets.string(), image.string()}, want);
    EXPECT_EQ(snapshot(assets), before) << "a refused import changed the assets";
  }
  CliResult import() const { return runCli({"labels", "import", assets.string(), image.string()}, s / "c"); }
};

const cv::Scalar kFuselageBgr(255, 0, 0);  // RGB (0, 0, 255)

}  // namespace

TEST(LabelImageBadInput, WrongSize) {
  Folder f;
  f.write(cv::Mat(f.rows + 1, f.cols, CV_8UC3, kFuselageBgr));
  f.expectRefusedUnchanged({"pixels; expected the grid's " + std::to_string(f.cols) + " x " + std::to_string(f.rows)});
  f.write(cv::Mat(2 * f.rows, 3 * f.cols, CV_8UC3, kFuselageBgr));  // not the same multiple of both
  f.expectRefusedUnchanged({"integer multiple"});
}

TEST(LabelImageBadInput, UnknownColours) {
  Folder f;
  ASSERT_EQ(runCli({"labels", "export", f.assets.string(), "-o", f.image.string()}, f.s / "c").status, 0);
  cv::Mat m = cv::imread(f.image.string(), cv::IMREAD_UNCHANGED);
  m.at<cv::Vec3b>(2, 3) = cv::Vec3b(10, 20, 30);
  f.write(m);
  f.expectRefusedUnchanged({"1 pixel has", "(row 2, column 3)", "RGB (30, 20, 10)"});
}

TEST(LabelImageBadInput, GreyPalette16BitAndAlphaFollowTheRules) {
  Folder f;
  // Grey 77 is no label's colour (grey RGB (77, 77, 77)).
  f.write(cv::Mat(f.rows, f.cols, CV_8UC1, cv::Scalar(77)));
  f.expectRefusedUnchanged({"RGB (77, 77, 77)"});
  // A palette whose one entry is not a label colour.
  const std::string plte = iotest::chunk("PLTE", std::string("\x0b\x16\x21", 3));
  f.write(iotest::handPng(std::uint32_t(f.cols), std::uint32_t(f.rows), 8, 3, std::size_t(f.cols), 0, plte));
  f.expectRefusedUnchanged({"RGB (11, 22, 33)"});
  // 16-bit samples that are no 8-bit value x 257.
  f.write(cv::Mat(f.rows, f.cols, CV_16UC3, cv::Scalar(1000, 0, 0)));
  f.expectRefusedUnchanged({"16-bit"});
  // Fully transparent RGBA: every cell keeps its label; nothing is written.
  f.write(cv::Mat(f.rows, f.cols, CV_8UC4, cv::Scalar(10, 20, 30, 0)));
  const CliResult r = f.import();
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(snapshot(f.assets), f.before);
  // The same kinds with label colours are read: a palette of fuselage blue.
  const std::string blue = iotest::chunk("PLTE", std::string("\x00\x00\xff", 3));
  f.write(iotest::handPng(std::uint32_t(f.cols), std::uint32_t(f.rows), 8, 3, std::size_t(f.cols), 0, blue));
  EXPECT_EQ(f.import().status, 0);
}

TEST(LabelImageBadInput, TruncatedAndNotAPng) {
  Folder f;
  ASSERT_EQ(runCli({"labels", "export", f.assets.string(), "-o", f.image.string()}, f.s / "c").status, 0);
  const std::string png = slurp(f.image);
  for (std::size_t cut : {std::size_t(0), std::size_t(7), std::size_t(30), png.size() / 2, png.size() - 1}) {
    f.write(png.substr(0, cut));
    SCOPED_TRACE(cut);
    f.expectRefusedUnchanged({});
  }
  f.write("GIF89a\x01\x00\x01\x00");
  f.expectRefusedUnchanged({"not a PNG"});
  expectRefused(f.s, {"labels", "import", f.assets.string(), (f.s / "absent.png").string()},
                {(f.s / "absent.png").string()});
  EXPECT_EQ(snapshot(f.assets), f.before);
}
