#include "climbcover/render/zbuffer.hpp"

#include <gtest/gtest.h>

using namespace climbcover::render;

namespace {
const cv::Vec3b kWhite(255, 255, 255), kRed(0, 0, 255), kBlue(255, 0, 0);
}

TEST(ZBuffer, TheNearerSplatWinsWhateverTheOrder) {
  ZBuffer a({20, 20}, kWhite), b({20, 20}, kWhite);
  a.splat({10.5, 10.5, 1.0}, 1, kRed);
  a.splat({10.5, 10.5, 2.0}, 1, kBlue);
  b.splat({10.5, 10.5, 2.0}, 1, kBlue);
  b.splat({10.5, 10.5, 1.0}, 1, kRed);
  EXPECT_EQ(a.image().at<cv::Vec3b>(10, 10), kRed);
  EXPECT_EQ(b.image().at<cv::Vec3b>(10, 10), kRed);
  EXPECT_EQ(cv::norm(a.image(), b.image(), cv::NORM_L1), 0);
  EXPECT_EQ(a.covered(), 9u);  // 3 x 3
  EXPECT_EQ(a.image().at<cv::Vec3b>(12, 12), kWhite);
}

TEST(ZBuffer, EqualDepthKeepsTheFirstWriter) {
  ZBuffer z({5, 5}, kWhite);
  z.splat({2, 2, 1.0}, 0, kRed);
  z.splat({2, 2, 1.0}, 0, kBlue);
  EXPECT_EQ(z.image().at<cv::Vec3b>(2, 2), kRed);
}

TEST(ZBuffer, LinesOnTheSurfaceWinWithTheirBiasAndHideBehindIt) {
  ZBuffer z({40, 10}, kWhite);
  for (int x = 0; x < 40; ++x) z.splat({x + 0.5, 5.5, 3.0}, 0, kBlue);
  z.line({2.5, 5.5, 3.0}, {20.5, 5.5, 3.0}, 0, kRed, 0.1);  // on the surface
  z.line({22.5, 5.5, 5.0}, {38.5, 5.5, 5.0}, 0, kRed, 0.1);  // behind it
  for (int x = 2; x <= 20; ++x) EXPECT_EQ(z.image().at<cv::Vec3b>(5, x), kRed) << x;
  for (int x = 22; x <= 38; ++x) EXPECT_EQ(z.image().at<cv::Vec3b>(5, x), kBlue) << x;
}

TEST(ZBuffer, OffImageAndNonFiniteAreIgnored) {
  ZBuffer z({8, 8}, kWhite);
  z.splat({-50, 3, 1}, 2, kRed);
  z.splat({NAN, 3, 1}, 2, kRed);
  z.line({-1e12, 0, 1}, {1e12, 0, 1}, 0, kRed, 0);
  EXPECT_EQ(z.covered(), 0u);
  z.splat({0.2, 0.2, 1}, 1, kRed);  // clipped at the corner
  EXPECT_EQ(z.covered(), 4u);
}
