// The planner's own connected components and border following (issue 15:
// the binary no longer links OpenCV) against the OpenCV 4.6 calls they
// replace, on random masks, on the region masks the planner builds, and on a
// real label image. The border passes are cut from the contours in list
// order, so points and order must agree exactly.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <cstdint>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../../src/plan/components.hpp"
#include "../../src/plan/contours.hpp"
#include "test_grids.hpp"

namespace climbcover {
namespace {

using Mask = std::vector<std::uint8_t>;

// OpenCV's labels renumbered by first cell in row-major order.
std::vector<std::int32_t> openCvComponents(int rows, int cols, const Mask& mask, int& n) {
  cv::Mat1b m(rows, cols, const_cast<std::uint8_t*>(mask.data()));
  cv::Mat1i l;
  n = cv::connectedComponents(m, l, 8, CV_32S) - 1;
  std::vector<std::int32_t> remap(std::size_t(n) + 1, 0), out(mask.size());
  int next = 0;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    const int v = l(int(k / std::size_t(cols)), int(k % std::size_t(cols)));
    if (v != 0 && remap[std::size_t(v)] == 0) remap[std::size_t(v)] = ++next;
    out[k] = remap[std::size_t(v)];
  }
  return out;
}

void expectSame(int rows, int cols, const Mask& mask, const std::string& what) {
  SCOPED_TRACE(what + " " + std::to_string(rows) + "x" + std::to_string(cols));
  int n_cv = 0;
  const std::vector<std::int32_t> want = openCvComponents(rows, cols, mask, n_cv);
  std::vector<std::int32_t> got(mask.size(), -1);
  EXPECT_EQ(labelComponents8(rows, cols, mask.data(), got.data()), n_cv);
  EXPECT_EQ(got, want);  // already numbered by first cell

  cv::Mat1b m(rows, cols);
  for (std::size_t k = 0; k < mask.size(); ++k) m(int(k / std::size_t(cols)), int(k % std::size_t(cols))) = mask[k];
  std::vector<std::vector<cv::Point>> cv_contours;
  cv::findContours(m, cv_contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  const std::vector<std::vector<ContourPoint>> mine = findContoursList(rows, cols, mask.data());
  ASSERT_EQ(mine.size(), cv_contours.size());
  for (std::size_t c = 0; c < mine.size(); ++c) {
    ASSERT_EQ(mine[c].size(), cv_contours[c].size()) << "contour " << c;
    for (std::size_t k = 0; k < mine[c].size(); ++k) {
      ASSERT_EQ(mine[c][k].x, cv_contours[c][k].x) << "contour " << c << " point " << k;
      ASSERT_EQ(mine[c][k].y, cv_contours[c][k].y) << "contour " << c << " point " << k;
    }
  }
}

TEST(Raster, RandomMasksOfEveryDensityAndShape) {
  std::mt19937 rng(15);
  const int sizes[][2] = {{1, 1}, {1, 7}, {7, 1}, {2, 2}, {3, 5}, {8, 8}, {17, 31}, {64, 40}, {5, 200}};
  for (const auto& s : sizes)
    for (int percent : {0, 5, 30, 50, 70, 95, 100})
      for (int rep = 0; rep < 6; ++rep) {
        Mask m(std::size_t(s[0] * s[1]));
        for (auto& v : m) v = int(rng() % 100) < percent ? std::uint8_t(1 + rng() % 255) : 0;
        expectSame(s[0], s[1], m, "random " + std::to_string(percent) + "%");
      }
}

TEST(Raster, BlobsWithHolesAndThinLines) {
  // Rectangles set and cleared in turn: nested holes, islands in holes,
  // one-cell-wide bridges and diagonal touches.
  std::mt19937 rng(7);
  for (int rep = 0; rep < 60; ++rep) {
    const int rows = 10 + int(rng() % 60), cols = 10 + int(rng() % 60);
    Mask m(std::size_t(rows * cols), 0);
    for (int r = 0; r < 12; ++r) {
      const int h = 1 + int(rng() % std::uint32_t(rows / 2)), w = 1 + int(rng() % std::uint32_t(cols / 2));
      const int i0 = int(rng() % std::uint32_t(rows - h + 1)), j0 = int(rng() % std::uint32_t(cols - w + 1));
      const std::uint8_t v = r % 3 == 2 ? 0 : 1;
      for (int i = i0; i < i0 + h; ++i)
        for (int j = j0; j < j0 + w; ++j) m[std::size_t(i * cols + j)] = v;
    }
    expectSame(rows, cols, m, "blobs " + std::to_string(rep));
  }
}

TEST(Raster, RegionMasksOfThePlanner) {
  // The masks traceBorderPasses and components() build: free-space regions
  // of random obstacle layouts, some across the seam.
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GridAssets a = climbcover::testing::randomAssets(seed, 90, 140, 25);
    const Traversability t = computeTraversability(a, 2);
    const GridGeometry& g = t.geometry;
    Mask free(g.cells());
    for (std::size_t k = 0; k < free.size(); ++k) free[k] = t.region[k] != 0;
    expectSame(g.i_max, g.j_max, free, "free space, seed " + std::to_string(seed));
    for (int r = 1; r <= std::min(t.regions, 4); ++r) {
      Mask m(g.cells());
      for (std::size_t k = 0; k < m.size(); ++k) m[k] = t.region[k] == r;
      expectSame(g.i_max, g.j_max, m, "region " + std::to_string(r) + ", seed " + std::to_string(seed));
    }
  }
}

TEST(Raster, LabelsOfARealImage) {
  // Each colour of the example's label figure as a mask: real outlines.
  const cv::Mat img = cv::imread(CLIMBCOVER_SOURCE_DIR "/docs/img/example-render-labels.png", cv::IMREAD_COLOR);
  ASSERT_FALSE(img.empty());
  std::set<std::uint32_t> colours;
  for (int i = 0; i < img.rows; i += 3)
    for (int j = 0; j < img.cols; j += 3) {
      const cv::Vec3b c = img.at<cv::Vec3b>(i, j);
      colours.insert(std::uint32_t(c[0]) | std::uint32_t(c[1]) << 8 | std::uint32_t(c[2]) << 16);
    }
  int tested = 0;
  for (std::uint32_t c : colours) {
    Mask m(std::size_t(img.rows) * std::size_t(img.cols));
    std::size_t set = 0;
    for (int i = 0; i < img.rows; ++i)
      for (int j = 0; j < img.cols; ++j) {
        const cv::Vec3b p = img.at<cv::Vec3b>(i, j);
        set += m[std::size_t(i) * std::size_t(img.cols) + std::size_t(j)] =
            (std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16) == c;
      }
    if (set < 50) continue;  // anti-aliased edge colours: many, tiny
    expectSame(img.rows, img.cols, m, "colour " + std::to_string(c));
    if (++tested == 8) break;
  }
  EXPECT_GE(tested, 3);
}

}  // namespace
}  // namespace climbcover
