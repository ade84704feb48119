// io/image_codec: libpng/libtiff in place of OpenCV's imgcodecs (issue 15).
// The oracle is OpenCV 4.6 itself: the encoders must write its bytes for the
// parameters climbcover used, and the decoders must return its Mats.
#include "climbcover/io/image_codec.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

namespace io = climbcover::io;

namespace {

std::string cvEncode(const char* ext, const cv::Mat& m, const std::vector<int>& params) {
  std::vector<uchar> buf;
  EXPECT_TRUE(cv::imencode(ext, m, buf, params));
  return std::string(buf.begin(), buf.end());
}

cv::Mat cvDecode(const std::string& bytes) {
  return cv::imdecode(std::vector<uchar>(bytes.begin(), bytes.end()), cv::IMREAD_UNCHANGED);
}

bool sameMat(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != b.type() || a.size() != b.size()) return false;
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), a.cols * a.elemSize()) != 0) return false;  // bitwise: NaN == NaN
  return true;
}

// Runs of few values, as label maps and figures are, and noise.
cv::Mat sample(int rows, int cols, int type, cv::RNG& rng) {
  cv::Mat m(rows, cols, type);
  rng.fill(m, cv::RNG::UNIFORM, 0, 4);
  if (rows > 4) m.rowRange(0, rows / 3).setTo(cv::Scalar::all(7));
  return m;
}

}  // namespace

TEST(ImageCodecPng, WritesOpenCvsBytesForEveryChannelCountAndSize) {
  cv::RNG rng(15);
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4})
    for (const cv::Size size : {cv::Size(1, 1), cv::Size(15, 7), cv::Size(232, 100), cv::Size(640, 333)}) {
      const cv::Mat m = sample(size.height, size.width, type, rng);
      EXPECT_EQ(io::encodePng(m, 6), cvEncode(".png", m, {cv::IMWRITE_PNG_COMPRESSION, 6}))
          << "type " << type << " size " << size;
      EXPECT_EQ(io::encodePng(m, 9), cvEncode(".png", m, {cv::IMWRITE_PNG_COMPRESSION, 9}));
    }
}

TEST(ImageCodecPng, DecodesAsImreadUnchanged) {
  cv::RNG rng(16);
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) {
    const cv::Mat m = sample(37, 53, type, rng);
    const std::string png = cvEncode(".png", m, {});
    const cv::Mat ours = io::decodePng(png);
    EXPECT_TRUE(sameMat(ours, cvDecode(png))) << "type " << type;
    EXPECT_TRUE(sameMat(ours, m)) << "type " << type;
  }
}

TEST(ImageCodecPng, UpFilterKeepsEveryPixel) {
  cv::RNG rng(17);
  const cv::Mat m = sample(998, 1880, CV_8UC3, rng);
  const std::string up = io::encodePng(m, 3, io::PngFilters::up);
  EXPECT_NE(up, io::encodePng(m, 6));
  EXPECT_TRUE(sameMat(io::decodePng(up), m));
  EXPECT_TRUE(sameMat(cvDecode(up), m));
}

TEST(ImageCodecPng, BrokenDataThrowsLibpngsReasonAndPrintsNothing) {
  cv::RNG rng(18);
  const std::string png = io::encodePng(sample(40, 40, CV_8UC3, rng), 6);
  ::testing::internal::CaptureStderr();
  for (const std::string& bad : {png.substr(0, png.size() / 2), std::string("not a png at all"), std::string()}) {
    try {
      io::decodePng(bad);
      ADD_FAILURE() << "decoded " << bad.size() << " bytes";
    } catch (const io::ImageCodecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("libpng error: ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(io::encodePng(cv::Mat(4, 4, CV_32FC1)), io::ImageCodecError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(ImageCodecTiff, WritesOpenCvsBytesForOneAndThreeChannels) {
  cv::RNG rng(19);
  for (int type : {CV_32FC1, CV_32FC3})
    for (const cv::Size size : {cv::Size(1, 1), cv::Size(9, 5), cv::Size(232, 100), cv::Size(1000, 3)}) {
      cv::Mat m(size, type);
      rng.fill(m, cv::RNG::UNIFORM, -3.0, 3.0);
      m.at<float>(0, 0) = std::numeric_limits<float>::quiet_NaN();
      const std::string cv_bytes = cvEncode(".tiff", m, {cv::IMWRITE_TIFF_COMPRESSION, 5});
      EXPECT_EQ(io::encodeFloatTiff(m), cv_bytes) << "type " << type << " size " << size;
      const cv::Mat ours = io::decodeFloatTiff(cv_bytes);
      EXPECT_TRUE(sameMat(ours, cvDecode(cv_bytes)));
      EXPECT_TRUE(sameMat(ours, m));  // bit for bit, NaN and channel order included
    }
}

TEST(ImageCodecTiff, RefusesWhatIsNotAFloatLayer) {
  cv::RNG rng(20);
  ::testing::internal::CaptureStderr();
  cv::Mat ints(10, 10, CV_16UC1);
  rng.fill(ints, cv::RNG::UNIFORM, 0, 100);
  const std::string tiff16 = cvEncode(".tiff", ints, {});
  cv::Mat four(6, 6, CV_32FC4, cv::Scalar::all(1));
  for (const std::string& bad : {tiff16, std::string("II*\0garbage", 11), std::string(),
                                 io::encodeFloatTiff(cv::Mat(8, 8, CV_32FC1, cv::Scalar(2))).substr(0, 20)}) {
    try {
      io::decodeFloatTiff(bad);
      ADD_FAILURE() << "decoded " << bad.size() << " bytes";
    } catch (const io::ImageCodecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("libtiff error: ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(io::encodeFloatTiff(four), io::ImageCodecError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}
