#include "climbcover/render/camera.hpp"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

using namespace climbcover::render;
using Eigen::Vector3d;

TEST(OrthoCamera, ProjectsByTheFormula) {
  // Looking down -z with +y up: right is +x.
  const OrthoCamera cam({0, 0, -1}, {0, 1, 0}, {1, 2, 3}, 10, {200, 100});
  EXPECT_TRUE(cam.right().isApprox(Vector3d(1, 0, 0)));
  auto at = [&](const Vector3d& p) { return cam.project(p); };
  EXPECT_DOUBLE_EQ(at({1, 2, 3}).x, 100);
  EXPECT_DOUBLE_EQ(at({1, 2, 3}).y, 50);
  EXPECT_DOUBLE_EQ(at({2, 2, 3}).x, 110);  // 1 m right = 10 px right
  EXPECT_DOUBLE_EQ(at({1, 3, 3}).y, 40);   // 1 m up = 10 px up
  EXPECT_DOUBLE_EQ(at({1, 2, 1}).depth, 2);  // 2 m further along -z
  EXPECT_DOUBLE_EQ(at({1, 2, 1}).x, 100);
}

TEST(OrthoCamera, UpIsMadeOrthogonalAndParallelIsRefused) {
  const OrthoCamera cam({1, 0, 0}, {1, 1, 0}, {0, 0, 0}, 1, {10, 10});
  EXPECT_TRUE(cam.up().isApprox(Vector3d(0, 1, 0)));
  EXPECT_TRUE(cam.right().isApprox(Vector3d(0, 0, 1)));
  EXPECT_THROW(OrthoCamera({0, 0, 1}, {0, 0, 2}, {0, 0, 0}, 1, {10, 10}), std::invalid_argument);
}

TEST(OrthoCamera, FitShowsEveryPointInsideTheMargin) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-5, 5);
  std::vector<Eigen::Vector3f> pts;
  for (int n = 0; n < 500; ++n) pts.push_back({u(rng), 0.3f * u(rng), 2 * u(rng) + 40});
  const Vector3d forward = Vector3d(1, -0.5, 0.7).normalized();
  const OrthoCamera cam = OrthoCamera::fit(pts, forward, {0, 1, 0}, {640, 320}, 12);
  double min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const auto& p : pts) {
    const Projected q = cam.project(p.cast<double>());
    min_x = std::min(min_x, q.x), max_x = std::max(max_x, q.x), min_y = std::min(min_y, q.y), max_y = std::max(max_y, q.y);
  }
  EXPECT_GE(min_x, 12 - 1e-6);
  EXPECT_LE(max_x, 640 - 12 + 1e-6);
  EXPECT_GE(min_y, 12 - 1e-6);
  EXPECT_LE(max_y, 320 - 12 + 1e-6);
  // Tight in one direction, centred in both.
  EXPECT_TRUE(std::abs(max_x - min_x - 616) < 1e-6 || std::abs(max_y - min_y - 296) < 1e-6);
  EXPECT_NEAR(min_x + max_x, 640, 1e-6);
  EXPECT_NEAR(min_y + max_y, 320, 1e-6);
}
