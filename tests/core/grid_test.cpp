#include "climbcover/core/grid.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace climbcover;

namespace {
GridGeometry make() {
  return GridGeometry::ring(100, 7, 0.24, -1.0);
}
}  // namespace

TEST(GridGeometry, CellCentresAndIndices) {
  GridGeometry g = make();
  EXPECT_EQ(g.cells(), 700u);
  EXPECT_NEAR(g.theta(0), -M_PI + M_PI / 100, 1e-12);
  EXPECT_NEAR(g.axial(6), -1 + 6.5 * 0.24, 1e-12);
  for (std::size_t k = 0; k < g.cells(); ++k) EXPECT_EQ(g.index(g.cell(k)), k);
  for (int i = 0; i < g.i_max; ++i) EXPECT_EQ(g.rowOf(g.theta(i)), i);
  for (int j = 0; j < g.j_max; ++j) EXPECT_EQ(g.colOf(g.axial(j)), j);
  EXPECT_EQ(g.colOf(-1.01), -1);
  EXPECT_EQ(g.colOf(1e9), g.j_max);
}

TEST(GridGeometry, SeamSeenFromBothSides) {
  GridGeometry g = make();
  // Just below +pi and just above -pi are the last and first rows.
  EXPECT_EQ(g.rowOf(M_PI - 1e-9), g.i_max - 1);
  EXPECT_EQ(g.rowOf(-M_PI + 1e-9), 0);
  EXPECT_EQ(g.rowOf(M_PI + 1e-9), 0);  // wraps
  EXPECT_EQ(g.wrapRow(-1), g.i_max - 1);
  EXPECT_EQ(g.wrapRow(g.i_max), 0);
  // Every row from five turns below to five above: the true modulo.
  for (int i = -5 * g.i_max; i <= 5 * g.i_max; ++i) {
    const int w = g.wrapRow(i);
    ASSERT_TRUE(w >= 0 && w < g.i_max) << i;
    ASSERT_EQ((i - w) % g.i_max, 0) << i;
  }
  EXPECT_TRUE(g.crossesSeam(0, g.i_max - 1));
  EXPECT_TRUE(g.crossesSeam(g.i_max - 1, 0));
  EXPECT_FALSE(g.crossesSeam(0, 1));
  EXPECT_FALSE(g.crossesSeam(g.i_max - 2, g.i_max - 1));
}

TEST(GridAssets, PointUsesInverseTransform) {
  GridAssets a;
  a.frame = CylFrame({1, 2, 3}, {0, 0, 1}, {0, 1, 0});
  a.resize(make());
  EXPECT_TRUE(std::isnan(a.radius[0]));
  const int i = 75;  // theta = pi/2 + dtheta/2: near the top
  a.radius[a.geometry.index(i, 2)] = 2.0f;
  Eigen::Vector3d p = a.point(i, 2);
  Cylindrical c = a.frame.toCylindrical(p);
  EXPECT_NEAR(c.rho, 2.0, 1e-6);
  EXPECT_NEAR(c.theta, a.geometry.theta(i), 1e-9);
  EXPECT_NEAR(c.axial, a.geometry.axial(2), 1e-9);
}
