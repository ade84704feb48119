// io/image_codec: libpng/libtiff in place of OpenCV's imgcodecs (issue 15).
// The oracle is OpenCV 4.6 itself: the encoders must write its bytes for the
// parameters climbcover used, and the decoders must return its Mats. The
// plain-TIFF reader that spares the binary libtiff is checked against
// libtiff (tiff_codec.hpp).
#include "climbcover/io/image_codec.hpp"

#include <gtest/gtest.h>
#include <tiffio.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <vector>

#include "climbcover/io/image_cv.hpp"
#include "tiff_codec.hpp"

namespace io = climbcover::io;

namespace {

// The codecs take io::Image; these compare through cv::Mat (image_cv.hpp).
namespace mat {
std::string encodePng(const cv::Mat& m, int level = 6, io::PngFilters f = io::PngFilters::adaptive) {
  return io::encodePng(io::toImage(m), level, f);
}
cv::Mat decodePng(const std::string& b) { return io::toMat(io::decodePng(b)); }
std::string encodeFloatTiff(const cv::Mat& m) { return io::encodeFloatTiff(io::toImage(m)); }
cv::Mat decodeFloatTiff(const std::string& b) { return io::toMat(io::decodeFloatTiff(b)); }
std::string encodeLibtiff(const cv::Mat& m) { return io::tiff::encodeLibtiff(io::toImage(m)); }
cv::Mat decodeLibtiff(const std::string& b) { return io::toMat(io::tiff::decodeLibtiff(b)); }
bool decodeBaseline(const std::string& b, cv::Mat& m) {
  io::Image image;
  const bool ok = io::tiff::decodeBaseline(b, image);
  m = ok ? io::toMat(image) : cv::Mat();
  return ok;
}
}  // namespace mat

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
      EXPECT_EQ(mat::encodePng(m, 6), cvEncode(".png", m, {cv::IMWRITE_PNG_COMPRESSION, 6}))
          << "type " << type << " size " << size;
      EXPECT_EQ(mat::encodePng(m, 9), cvEncode(".png", m, {cv::IMWRITE_PNG_COMPRESSION, 9}));
    }
}

TEST(ImageCodecPng, DecodesAsImreadUnchanged) {
  cv::RNG rng(16);
  for (int type : {CV_8UC1, CV_8UC3, CV_8UC4, CV_16UC1, CV_16UC3, CV_16UC4}) {
    const cv::Mat m = sample(37, 53, type, rng);
    const std::string png = cvEncode(".png", m, {});
    const cv::Mat ours = mat::decodePng(png);
    EXPECT_TRUE(sameMat(ours, cvDecode(png))) << "type " << type;
    EXPECT_TRUE(sameMat(ours, m)) << "type " << type;
  }
}

TEST(ImageCodecPng, UpFilterKeepsEveryPixel) {
  cv::RNG rng(17);
  const cv::Mat m = sample(998, 1880, CV_8UC3, rng);
  const std::string up = mat::encodePng(m, 3, io::PngFilters::up);
  EXPECT_NE(up, mat::encodePng(m, 6));
  EXPECT_TRUE(sameMat(mat::decodePng(up), m));
  EXPECT_TRUE(sameMat(cvDecode(up), m));
}

TEST(ImageCodecPng, BrokenDataThrowsLibpngsReasonAndPrintsNothing) {
  cv::RNG rng(18);
  const std::string png = mat::encodePng(sample(40, 40, CV_8UC3, rng), 6);
  ::testing::internal::CaptureStderr();
  for (const std::string& bad : {png.substr(0, png.size() / 2), std::string("not a png at all"), std::string()}) {
    try {
      mat::decodePng(bad);
      ADD_FAILURE() << "decoded " << bad.size() << " bytes";
    } catch (const io::ImageCodecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("libpng error: ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(mat::encodePng(cv::Mat(4, 4, CV_32FC1)), io::ImageCodecError);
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
      EXPECT_EQ(mat::encodeFloatTiff(m), cv_bytes) << "type " << type << " size " << size;
      const cv::Mat ours = mat::decodeFloatTiff(cv_bytes);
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
                                 mat::encodeFloatTiff(cv::Mat(8, 8, CV_32FC1, cv::Scalar(2))).substr(0, 20)}) {
    try {
      mat::decodeFloatTiff(bad);
      ADD_FAILURE() << "decoded " << bad.size() << " bytes";
    } catch (const io::ImageCodecError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("libtiff error: ", 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(mat::encodeFloatTiff(four), io::ImageCodecError);
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

// ---- The plain-TIFF reader (tiff_codec.hpp) against libtiff ------------------

namespace {

namespace tiff = climbcover::io::tiff;

// A float TIFF written by libtiff itself in a form climbcover never writes.
std::string libtiffFile(const cv::Mat& m, bool big_endian, bool tiled, std::uint16_t compression) {
  const std::string path = ::testing::TempDir() + "/climbcover_tiff_" + std::to_string(::getpid()) + ".tiff";
  TIFF* t = TIFFOpen(path.c_str(), big_endian ? "wb" : "wl");
  EXPECT_NE(t, nullptr);
  const int ch = m.channels();
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, m.cols);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, m.rows);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, 32);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, ch);
  TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_IEEEFP);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, ch > 1 ? PHOTOMETRIC_RGB : PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_COMPRESSION, compression);
  std::vector<float> rgb(std::size_t(m.cols) * ch);
  auto fileRow = [&](int y) {  // BGR Mat -> RGB file, as encodeFloatTiff
    const float* p = m.ptr<float>(y);
    for (int x = 0; x < m.cols * ch; x += ch)
      for (int c = 0; c < ch; ++c) rgb[std::size_t(x + c)] = p[x + (ch == 3 ? 2 - c : c)];
    return rgb.data();
  };
  if (tiled) {
    TIFFSetField(t, TIFFTAG_TILEWIDTH, 16);
    TIFFSetField(t, TIFFTAG_TILELENGTH, 16);
    std::vector<float> tile(16 * 16 * std::size_t(ch), 0.f);
    for (int y0 = 0; y0 < m.rows; y0 += 16)
      for (int x0 = 0; x0 < m.cols; x0 += 16) {
        std::fill(tile.begin(), tile.end(), 0.f);
        for (int y = y0; y < std::min(m.rows, y0 + 16); ++y) {
          const float* r = fileRow(y);
          for (int x = x0; x < std::min(m.cols, x0 + 16); ++x)
            for (int c = 0; c < ch; ++c) tile[(std::size_t(y - y0) * 16 + (x - x0)) * ch + c] = r[x * ch + c];
        }
        EXPECT_GE(TIFFWriteTile(t, tile.data(), x0, y0, 0, 0), 0);
      }
  } else {
    TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 3);
    for (int y = 0; y < m.rows; ++y) EXPECT_EQ(TIFFWriteScanline(t, fileRow(y), y, 0), 1);
  }
  TIFFClose(t);
  std::ifstream in(path, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::remove(path.c_str());
  return bytes;
}

cv::Mat randomFloats(cv::Size size, int type, cv::RNG& rng) {
  cv::Mat m(size, type);
  rng.fill(m, cv::RNG::UNIFORM, -3.0, 3.0);
  m.at<float>(0, 0) = std::numeric_limits<float>::quiet_NaN();
  return m;
}

}  // namespace

TEST(ImageCodecTiff, PlainFilesReadWithoutLibtiffAsLibtiffReadsThem) {
  cv::RNG rng(21);
  for (int type : {CV_32FC1, CV_32FC3})
    for (const cv::Size size : {cv::Size(1, 1), cv::Size(9, 5), cv::Size(232, 100), cv::Size(1000, 3),
                                cv::Size(2049, 2), cv::Size(3, 1000)}) {
      const cv::Mat m = randomFloats(size, type, rng);
      for (const std::string& bytes : {mat::encodeLibtiff(m), cvEncode(".tiff", m, {cv::IMWRITE_TIFF_COMPRESSION, 5})}) {
        cv::Mat plain;
        ASSERT_TRUE(mat::decodeBaseline(bytes, plain)) << "type " << type << " size " << size;
        EXPECT_TRUE(sameMat(plain, mat::decodeLibtiff(bytes)));
        EXPECT_TRUE(sameMat(plain, m));
        EXPECT_TRUE(sameMat(mat::decodeFloatTiff(bytes), m));
      }
    }
}

TEST(ImageCodecTiff, OtherTiffsAreLeftToLibtiff) {
  cv::RNG rng(22);
  for (int type : {CV_32FC1, CV_32FC3}) {
    const cv::Mat m = randomFloats(cv::Size(37, 21), type, rng);
    const std::string files[] = {libtiffFile(m, true, false, COMPRESSION_NONE),
                                 libtiffFile(m, false, true, COMPRESSION_NONE),
                                 libtiffFile(m, false, false, COMPRESSION_ADOBE_DEFLATE),
                                 libtiffFile(m, false, false, COMPRESSION_LZW)};
    for (const std::string& f : files) {
      cv::Mat plain;
      EXPECT_FALSE(mat::decodeBaseline(f, plain));
      EXPECT_TRUE(plain.empty());
      EXPECT_TRUE(sameMat(mat::decodeFloatTiff(f), m)) << "type " << type;  // through the plugin
    }
    // OpenCV's default for float RGB: SGI LogLuv, which libtiff refuses as
    // a layer, and so the plain reader's way must too, with libtiff's words.
    if (type == CV_32FC3) {
      const std::string logluv = cvEncode(".tiff", m, {});
      cv::Mat plain;
      EXPECT_FALSE(mat::decodeBaseline(logluv, plain));
      auto message = [&](auto decode) {
        try {
          decode(logluv);
        } catch (const io::ImageCodecError& e) {
          return std::string(e.what());
        }
        return std::string("decoded");
      };
      EXPECT_EQ(message(mat::decodeFloatTiff), message(mat::decodeLibtiff));
      EXPECT_EQ(message(mat::decodeFloatTiff), "libtiff error: not 32-bit float samples");
    }
  }
}

TEST(ImageCodecTiff, PlainReaderAcceptsNothingLibtiffReadsOtherwise) {
  // Every prefix of a plain file, and every byte of its header and
  // directory set to other values: what the plain reader accepts, libtiff
  // reads to the same pixels; what it declines goes to libtiff unchanged.
  cv::RNG rng(23);
  ::testing::internal::CaptureStderr();
  for (int type : {CV_32FC1, CV_32FC3}) {
    const std::string good = mat::encodeLibtiff(randomFloats(cv::Size(7, 5), type, rng));
    cv::Mat plain;
    for (std::size_t n = 0; n < good.size(); ++n) EXPECT_FALSE(mat::decodeBaseline(good.substr(0, n), plain)) << n;
    std::uint32_t ifd = 0;
    std::memcpy(&ifd, good.data() + 4, 4);
    int accepted = 0;
    for (std::size_t at = 0; at < good.size(); ++at) {
      if (at >= 8 && at < ifd) continue;  // the pixels themselves
      for (unsigned v : {0u, 1u, 2u, 3u, 4u, 0x20u, 0xffu}) {
        std::string bad = good;
        if (std::uint8_t(bad[at]) == v) continue;
        bad[at] = char(v);
        cv::Mat ours;
        if (!mat::decodeBaseline(bad, ours)) continue;
        ++accepted;
        cv::Mat theirs;
        try {
          theirs = mat::decodeLibtiff(bad);
        } catch (const io::ImageCodecError& e) {
          ADD_FAILURE() << "byte " << at << " = " << v << ": libtiff refuses what the plain reader read: " << e.what();
          continue;
        }
        EXPECT_TRUE(sameMat(ours, theirs)) << "byte " << at << " = " << v;
      }
    }
    EXPECT_GT(accepted, 0);  // some edits (a dimension, a strip offset) stay plain
  }
  ::testing::internal::GetCapturedStderr();
}
