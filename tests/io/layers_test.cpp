// The image layers: exact round trips (floats bit for bit, NaN and negative
// values included), the file conventions (RGB colours, nx in OpenCV's
// channel 0) and one test per refusal.
#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include "io_test_util.hpp"

using namespace climbcover;
using iotest::expectInputError;
using iotest::sameBits;

namespace {
const std::string kPng = "assets/labels.png";
const std::string kRad = "assets/radius.tiff";
const std::string kNrm = "assets/normals.tiff";

std::string encodeMat(const char* ext, const cv::Mat& m, const std::vector<int>& params = {}) {
  std::vector<uchar> buf;
  EXPECT_TRUE(cv::imencode(ext, m, buf, params));
  return std::string(buf.begin(), buf.end());
}

cv::Mat decodeMat(const std::string& bytes) {
  return cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8U, const_cast<char*>(bytes.data())), cv::IMREAD_UNCHANGED);
}


// Floats that a careless codec would change: NaN payloads, -0, denormals,
// negatives, extremes.
std::vector<float> trickyFloats(std::size_t n) {
  const float special[] = {std::numeric_limits<float>::quiet_NaN(), -0.0f, 1e-45f, -1e-38f, -0.75f,
                           std::numeric_limits<float>::max(), 3.4028e38f, 1.0f / 3.0f};
  std::vector<float> v(n);
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-5, 5);
  for (std::size_t k = 0; k < n; ++k) v[k] = k < 8 ? special[k] : u(rng);
  std::uint32_t payload = 0x7fc01234u;  // a NaN with a payload
  std::memcpy(&v[8], &payload, 4);
  return v;
}
}  // namespace

TEST(LabelsPng, PixelsAreTheLabelColoursInRgbAndRoundTrip) {
  const io::AssetsFile a = iotest::sampleAssets();
  const GridGeometry& g = a.grid.geometry;
  const std::string png = io::encodeLabelsPng(a.grid);
  EXPECT_EQ(png, io::encodeLabelsPng(a.grid));  // deterministic
  const cv::Mat m = decodeMat(png);
  ASSERT_EQ(m.type(), CV_8UC3);
  ASSERT_EQ(m.rows, g.i_max);  // rows are theta
  ASSERT_EQ(m.cols, g.j_max);  // columns the axis
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const Rgb c = a.grid.labels.find(a.grid.label[g.index(i, j)])->color;
      const cv::Vec3b px = m.at<cv::Vec3b>(i, j);  // OpenCV hands back BGR
      ASSERT_EQ(px, cv::Vec3b(c[2], c[1], c[0])) << i << "," << j;
    }
  EXPECT_EQ(io::decodeLabelsPng(png, g, a.grid.labels, kPng), a.grid.label);
}

TEST(LabelsPng, EncodingAnUnknownLabelIsACallerBug) {
  io::AssetsFile a = iotest::sampleAssets();
  a.grid.label[17] = 77;
  EXPECT_THROW(io::encodeLabelsPng(a.grid), std::invalid_argument);
}

TEST(LabelsPngRefuses, WrongSize) {
  const io::AssetsFile a = iotest::sampleAssets();
  GridGeometry other = a.grid.geometry;
  other.j_max = 24;
  expectInputError([&] { io::decodeLabelsPng(io::encodeLabelsPng(a.grid), other, a.grid.labels, kPng); },
                   {kPng, "25 columns x 40 rows", "expected 24 columns x 40 rows"});
}

TEST(LabelsPngRefuses, UnknownColoursWithCountAndFirstPixel) {
  const io::AssetsFile a = iotest::sampleAssets();
  cv::Mat m = decodeMat(io::encodeLabelsPng(a.grid));
  m.at<cv::Vec3b>(3, 7) = cv::Vec3b(3, 2, 1);  // RGB (1, 2, 3)
  m.at<cv::Vec3b>(5, 2) = cv::Vec3b(3, 2, 1);
  m.at<cv::Vec3b>(9, 9) = cv::Vec3b(0, 0, 254);
  expectInputError([&] { io::decodeLabelsPng(encodeMat(".png", m), a.grid.geometry, a.grid.labels, kPng); },
                   {kPng, "3 pixels", "(row 3, column 7)", "RGB (1, 2, 3)"});
}

TEST(LabelsPngRefuses, GreyPaletteAlphaAnd16Bit) {
  const io::AssetsFile a = iotest::sampleAssets();
  const GridGeometry& g = a.grid.geometry;
  auto refuse = [&](const std::string& bytes, const std::string& what) {
    expectInputError([&] { io::decodeLabelsPng(bytes, g, a.grid.labels, kPng); }, {kPng, what});
  };
  refuse(encodeMat(".png", cv::Mat(40, 25, CV_8UC1, cv::Scalar(0))), "greyscale");
  refuse(encodeMat(".png", cv::Mat(40, 25, CV_8UC4, cv::Scalar(255, 0, 0, 255))), "RGBA");
  refuse(encodeMat(".png", cv::Mat(40, 25, CV_16UC3, cv::Scalar(0, 0, 65535))), "16-bit");
  const std::string plte = iotest::chunk("PLTE", std::string("\0\0\xff", 3));
  refuse(iotest::handPng(25, 40, 8, 3, 25, 0, plte), "palette");
  refuse(iotest::handPng(25, 40, 8, 4, 50), "greyscale with alpha");
  // RGB with a tRNS chunk: OpenCV would hand back 4 channels.
  refuse(iotest::handPng(25, 40, 8, 2, 75, 0, iotest::chunk("tRNS", std::string(6, '\0'))), "tRNS");
  // Sanity: the hand-made writer makes PNGs the decoder accepts (all black = empty).
  EXPECT_EQ(io::decodeLabelsPng(iotest::handPng(25, 40, 8, 2, 75), g, a.grid.labels, kPng),
            std::vector<LabelId>(g.cells(), label::kEmpty));
}

TEST(LabelsPngRefuses, EmptyGarbageTruncatedAndCorrupt) {
  const io::AssetsFile a = iotest::sampleAssets();
  const GridGeometry& g = a.grid.geometry;
  const std::string png = io::encodeLabelsPng(a.grid);
  auto refuse = [&](const std::string& bytes, const std::string& what) {
    expectInputError([&] { io::decodeLabelsPng(bytes, g, a.grid.labels, kPng); }, {kPng, what});
  };
  refuse("", "empty");
  refuse("GIF89a not a png at all", "not a PNG");
  refuse(png.substr(0, 20), "truncated");
  refuse(png.substr(0, png.size() / 2), "truncated");
  refuse(png.substr(0, png.size() - 1), "truncated");
  std::string flipped = png;
  flipped[png.size() / 2] ^= 0x10;  // inside IDAT
  refuse(flipped, "CRC");
  refuse(encodeMat(".tiff", decodeMat(png)), "not a PNG");
}

TEST(LabelsPngRefuses, CorruptImageDataQuietlyWithLibpngsReason) {
  // Chunks and CRCs intact, deflate data broken: only libpng can tell, and
  // it prints to stderr itself. The reason must land in our one line instead.
  const io::AssetsFile a = iotest::sampleAssets();
  std::string ihdr = iotest::be32(25) + iotest::be32(40);
  ihdr += std::string("\x08\x02\0\0\0", 5);
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + iotest::chunk("IHDR", ihdr) +
                          iotest::chunk("IDAT", "\x78\x01not deflate at all") + iotest::chunk("IEND", "");
  ::testing::internal::CaptureStderr();
  expectInputError([&] { io::decodeLabelsPng(png, a.grid.geometry, a.grid.labels, kPng); },
                   {kPng, "cannot be decoded", "libpng error"});
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(RadiusTiff, RoundTripsBitForBitIncludingNaN) {
  io::AssetsFile a = iotest::sampleAssets();
  a.grid.radius = trickyFloats(a.grid.radius.size());
  const std::string tiff = io::encodeRadiusTiff(a.grid);
  EXPECT_EQ(tiff, io::encodeRadiusTiff(a.grid));
  EXPECT_TRUE(sameBits(io::decodeRadiusTiff(tiff, a.grid.geometry, kRad), a.grid.radius));
  const cv::Mat m = decodeMat(tiff);  // the file as any OpenCV user reads it
  ASSERT_EQ(m.type(), CV_32FC1);
  EXPECT_TRUE(std::isnan(m.at<float>(0, 0)));
  EXPECT_EQ(m.at<float>(0, 4), -0.75f);
}

TEST(NormalsTiff, RoundTripsBitForBitWithNxInOpenCvChannel0) {
  io::AssetsFile a = iotest::sampleAssets();
  a.grid.normal = trickyFloats(a.grid.normal.size());
  a.grid.normal[3 * 30] = -0.6f;  // cell 30: a distinct (nx, ny, nz)
  a.grid.normal[3 * 30 + 1] = 0.0f;
  a.grid.normal[3 * 30 + 2] = 0.8f;
  const std::string tiff = io::encodeNormalsTiff(a.grid);
  EXPECT_EQ(tiff, io::encodeNormalsTiff(a.grid));
  EXPECT_TRUE(sameBits(io::decodeNormalsTiff(tiff, a.grid.geometry, kNrm), a.grid.normal));
  iotest::TempDir t;
  io::writeFile(t / "normals.tiff", tiff);
  const cv::Mat m = cv::imread((t / "normals.tiff").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(m.type(), CV_32FC3);
  const cv::Vec3f n = m.at<cv::Vec3f>(a.grid.geometry.cell(30).i, a.grid.geometry.cell(30).j);
  EXPECT_EQ(n[0], -0.6f);  // nx, negative and intact
  EXPECT_EQ(n[2], 0.8f);
}

TEST(NormalsTiff, OpenCvsDefaultLogLuvWouldLoseNegativesAndIsRefused) {
  // Why the compression parameter matters: OpenCV's default for 3-channel
  // float TIFF is lossy LogLuv. Such a file is refused, not misread.
  io::AssetsFile a = iotest::sampleAssets();
  const cv::Mat m(a.grid.geometry.i_max, a.grid.geometry.j_max, CV_32FC3, a.grid.normal.data());
  const std::string lossy = encodeMat(".tiff", m);
  const cv::Mat back = decodeMat(lossy);
  bool changed = std::memcmp(back.data, m.data, m.total() * m.elemSize()) != 0;
  EXPECT_TRUE(changed) << "OpenCV no longer writes LogLuv by default; the refusal below is moot";
  expectInputError([&] { io::decodeNormalsTiff(lossy, a.grid.geometry, kNrm); }, {kNrm, "LogLuv"});
}

TEST(FloatTiffRefuses, WrongChannelsDepthSizeAndGarbage) {
  const io::AssetsFile a = iotest::sampleAssets();
  const GridGeometry& g = a.grid.geometry;
  const int rows = g.i_max, cols = g.j_max;
  const std::vector<int> lzw{cv::IMWRITE_TIFF_COMPRESSION, 5};
  const std::string rgb = encodeMat(".tiff", cv::Mat(rows, cols, CV_32FC3, cv::Scalar(0, 0, 1)), lzw);
  const std::string grey = encodeMat(".tiff", cv::Mat(rows, cols, CV_32FC1, cv::Scalar(2)), lzw);
  expectInputError([&] { io::decodeRadiusTiff(rgb, g, kRad); }, {kRad, "3 channel(s), expected 1"});
  expectInputError([&] { io::decodeNormalsTiff(grey, g, kNrm); }, {kNrm, "1 channel(s), expected 3"});
  expectInputError([&] { io::decodeRadiusTiff(encodeMat(".tiff", cv::Mat(rows, cols, CV_8UC1)), g, kRad); },
                   {kRad, "8-bit unsigned integer", "32-bit float"});
  expectInputError([&] { io::decodeRadiusTiff(encodeMat(".tiff", cv::Mat(rows, cols, CV_16UC1)), g, kRad); },
                   {kRad, "16-bit unsigned integer"});
  expectInputError([&] { io::decodeRadiusTiff(encodeMat(".tiff", cv::Mat(rows, cols, CV_64FC1), lzw), g, kRad); },
                   {kRad, "64-bit float"});
  expectInputError(
      [&] { io::decodeRadiusTiff(encodeMat(".tiff", cv::Mat(cols, rows, CV_32FC1, cv::Scalar(1)), lzw), g, kRad); },
      {kRad, "40 columns x 25 rows", "expected 25 columns x 40 rows"});
  expectInputError([&] { io::decodeRadiusTiff("", g, kRad); }, {kRad, "empty"});
  expectInputError([&] { io::decodeRadiusTiff("II*\0garbage-garbage", g, kRad); }, {kRad});
  expectInputError([&] { io::decodeRadiusTiff(std::string("II+\0\x08\0\0\0", 8) + std::string(16, '\0'), g, kRad); },
                   {kRad, "BigTIFF"});
  expectInputError([&] { io::decodeRadiusTiff(io::encodeLabelsPng(a.grid), g, kRad); }, {kRad, "not a TIFF"});
  const std::string good = io::encodeRadiusTiff(a.grid);
  // OpenCV puts the directory at the end; only its last 4 bytes (the
  // next-directory pointer) are not needed to read the image.
  for (std::size_t cut : {std::size_t(10), good.size() / 2, good.size() - 6})
    expectInputError([&] { io::decodeRadiusTiff(good.substr(0, cut), g, kRad); }, {kRad});
}

TEST(ValidateLayers, RefusesEachBadValueNamingTheLayerAndCell) {
  const io::LayerSources src{kPng, kRad, kNrm};
  const io::AssetsFile good = iotest::sampleAssets();
  EXPECT_NO_THROW(io::validateLayers(good.grid, src));
  const std::size_t k = good.grid.geometry.index(5, 6);  // a fuselage cell
  auto refuse = [&](auto mutate, std::vector<std::string> what) {
    io::AssetsFile a = good;
    mutate(a.grid);
    expectInputError([&] { io::validateLayers(a.grid, src); }, what);
  };
  refuse([&](GridAssets& g) { g.radius[k] = INFINITY; }, {kRad, "1 cell with an infinite", "(row 5, column 6)"});
  refuse([&](GridAssets& g) { g.radius[k] = -1.0f; }, {kRad, "negative"});
  refuse([&](GridAssets& g) { g.radius[k] = NAN; }, {kRad, "1 traversable cell without a radius", "(row 5, column 6)", "'fuselage'"});
  refuse([&](GridAssets& g) { g.normal[3 * k + 1] = NAN; }, {kNrm, "not finite", "(row 5, column 6)"});
  refuse([&](GridAssets& g) { g.normal[3 * k + 2] = INFINITY; }, {kNrm, "not finite"});
  refuse([&](GridAssets& g) { g.normal[3 * k] *= 2; g.normal[3 * k + 1] *= 2; g.normal[3 * k + 2] *= 2; },
         {kNrm, "not unit length", "(row 5, column 6)"});
  refuse([&](GridAssets& g) { g.label[k] = 42; }, {kPng, "not in the label table", "id 42"});
  // Cells without a surface may keep a zero normal.
  io::AssetsFile a = good;
  const std::size_t empty = a.grid.geometry.index(0, 0);
  ASSERT_TRUE(std::isnan(a.grid.radius[empty]));
  EXPECT_EQ(a.grid.normal[3 * empty], 0.0f);
  EXPECT_NO_THROW(io::validateLayers(a.grid, src));
}
