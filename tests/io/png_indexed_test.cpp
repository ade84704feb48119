// io/png_indexed: palette PNGs for figures (plan.png). Oracles: OpenCV's
// and libpng's decoders (the pixels come back exactly), the colour count
// (more than 256 is declined, 256 is not), and the bytes (the same pixels
// give the same file, whatever the stride).
#include "climbcover/io/png_indexed.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <set>
#include <string>
#include <vector>

#include "climbcover/io/image_codec.hpp"
#include "climbcover/io/image_cv.hpp"

namespace io = climbcover::io;

namespace {

std::optional<std::string> encode(const cv::Mat& m) {
  return io::encodePngIndexed(m.data, m.step, m.cols, m.rows);
}

bool samePixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.type() != b.type() || a.size() != b.size()) return false;
  for (int y = 0; y < a.rows; ++y)
    if (std::memcmp(a.ptr(y), b.ptr(y), std::size_t(a.cols) * a.elemSize()) != 0) return false;
  return true;
}

// `colours` distinct BGR colours in runs, with rows repeated (as a figure
// drawn several pixels a cell is) and rows that differ from the one above.
cv::Mat figureLike(int rows, int cols, int colours, cv::RNG& rng) {
  std::vector<cv::Vec3b> palette;
  std::set<int> seen;
  while (int(palette.size()) < colours) {
    const int c = int(rng.uniform(0, 1 << 24));
    if (seen.insert(c).second) palette.push_back({uchar(c), uchar(c >> 8), uchar(c >> 16)});
  }
  cv::Mat m(rows, cols, CV_8UC3);
  int next = 0;  // every colour appears at least once when there is room
  for (int y = 0; y < rows; ++y) {
    if (y > 0 && rng.uniform(0, 3) == 0) {
      m.row(y - 1).copyTo(m.row(y));
      continue;
    }
    for (int x = 0; x < cols;) {
      const int run = rng.uniform(1, 40);
      const cv::Vec3b c = next < colours ? palette[std::size_t(next++)] : palette[std::size_t(rng.uniform(0, colours))];
      for (int k = 0; k < run && x < cols; ++k, ++x) m.at<cv::Vec3b>(y, x) = c;
    }
  }
  return m;
}

int countColours(const cv::Mat& m) {
  std::set<int> s;
  for (int y = 0; y < m.rows; ++y)
    for (int x = 0; x < m.cols; ++x) {
      const cv::Vec3b c = m.at<cv::Vec3b>(y, x);
      s.insert(c[0] | c[1] << 8 | c[2] << 16);
    }
  return int(s.size());
}

}  // namespace

TEST(PngIndexed, DecodesToTheSamePixelsWithOpenCvAndLibpng) {
  cv::RNG rng(13);
  for (const cv::Size size : {cv::Size(1, 1), cv::Size(1, 9), cv::Size(9, 1), cv::Size(37, 23), cv::Size(1880, 998)})
    for (int colours : {1, 2, 17, 256}) {
      const cv::Mat m = figureLike(size.height, size.width, colours, rng);
      const std::optional<std::string> png = encode(m);
      ASSERT_TRUE(png) << size << " " << colours << " colours";
      EXPECT_EQ(png->substr(1, 3), "PNG");
      EXPECT_EQ(std::uint8_t((*png)[25]), 3) << "colour type: palette";
      const cv::Mat by_opencv = cv::imdecode(std::vector<uchar>(png->begin(), png->end()), cv::IMREAD_UNCHANGED);
      EXPECT_TRUE(samePixels(by_opencv, m)) << size << " " << colours;
      EXPECT_TRUE(samePixels(io::toMat(io::decodePng(*png)), m)) << size << " " << colours;
    }
}

TEST(PngIndexed, DeclinesMoreThan256Colours) {
  cv::RNG rng(14);
  const cv::Mat m = figureLike(64, 300, 257, rng);
  ASSERT_EQ(countColours(m), 257);
  EXPECT_FALSE(encode(m));
  // The 257th colour in the very last pixel (read byte by byte there).
  cv::Mat n = figureLike(64, 300, 256, rng);
  ASSERT_EQ(countColours(n), 256);
  ASSERT_TRUE(encode(n));
  cv::Vec3b fresh(0, 0, 0);
  for (bool used = true; used;) {
    fresh = {uchar(rng.uniform(0, 256)), uchar(rng.uniform(0, 256)), uchar(rng.uniform(0, 256))};
    used = false;
    for (int y = 0; y < n.rows; ++y)
      for (int x = 0; x < n.cols; ++x) used |= n.at<cv::Vec3b>(y, x) == fresh;
  }
  n.at<cv::Vec3b>(n.rows - 1, n.cols - 1) = fresh;
  EXPECT_FALSE(encode(n));
}

TEST(PngIndexed, SamePixelsGiveTheSameBytesWhateverTheStride) {
  cv::RNG rng(15);
  const cv::Mat m = figureLike(50, 70, 30, rng);
  cv::Mat wide(60, 90, CV_8UC3, cv::Scalar(1, 2, 3));
  m.copyTo(wide(cv::Rect(7, 5, 70, 50)));
  const cv::Mat roi = wide(cv::Rect(7, 5, 70, 50));  // stride 270 bytes, not 210
  ASSERT_NE(roi.step, m.step);
  EXPECT_EQ(*encode(roi), *encode(m));
  EXPECT_EQ(*encode(m), *encode(m.clone()));
  // Not the pixels of another image: one pixel changed changes the file.
  cv::Mat other = m.clone();
  other.at<cv::Vec3b>(25, 35)[0] ^= 1;
  EXPECT_NE(*encode(other), *encode(m));
  EXPECT_TRUE(samePixels(io::toMat(io::decodePng(*encode(other))), other));
}

TEST(PngIndexed, RefusesAnEmptyImage) {
  EXPECT_THROW(io::encodePngIndexed(nullptr, 0, 0, 5), std::invalid_argument);
}
