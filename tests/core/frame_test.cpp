#include "climbcover/core/frame.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>

using namespace climbcover;

TEST(CylFrame, TopIsPlusHalfPi) {
  // Axis along +x, up +z: the point above the axis has theta = +pi/2.
  CylFrame f({0, 0, 0}, {1, 0, 0}, {0, 0, 1});
  EXPECT_NEAR(f.toCylindrical({3, 0, 2}).theta, M_PI / 2, 1e-12);
  EXPECT_NEAR(f.toCylindrical({3, 0, -2}).theta, -M_PI / 2, 1e-12);
  EXPECT_NEAR(f.toCylindrical({3, 0, -2}).rho, 2, 1e-12);
  EXPECT_NEAR(f.toCylindrical({3, 0, -2}).axial, 3, 1e-12);
  // Right-handed: ex x ey = ez.
  EXPECT_NEAR((f.ex().cross(f.ey()) - f.ez()).norm(), 0, 1e-12);
}

TEST(CylFrame, RoundTripUnderRandomFrames) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-5, 5);
  for (int k = 0; k < 200; ++k) {
    Eigen::Vector3d o(u(rng), u(rng), u(rng)), a(u(rng), u(rng), u(rng)), up(u(rng), u(rng), u(rng));
    CylFrame f(o, a, up);
    Eigen::Vector3d p(u(rng), u(rng), u(rng));
    Cylindrical c = f.toCylindrical(p);
    EXPECT_LE(c.theta, M_PI);
    EXPECT_GE(c.theta, -M_PI);
    EXPECT_NEAR((f.toCartesian(c.rho, c.theta, c.axial) - p).norm(), 0, 1e-9);
  }
}

TEST(CylFrame, UpParallelToAxisIsRejected) {
  EXPECT_THROW(CylFrame({0, 0, 0}, {0, 0, 1}, {0, 0, 3}), std::invalid_argument);
  EXPECT_THROW(CylFrame({0, 0, 0}, {0, 0, 0}, {0, 1, 0}), std::invalid_argument);
}
