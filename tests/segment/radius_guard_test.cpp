// The R guard on hand-made grids: smooth skin passes, a step over the limit
// is found with its place, across the theta seam too; obstacles are ignored.
#include "climbcover/segment/radius_guard.hpp"

#include <gtest/gtest.h>

using namespace climbcover;

namespace {
GridAssets ring(float r) {
  GridAssets g;
  g.labels = LabelTable::paper();
  g.resize(GridGeometry::ring(20, 10, 0.5));
  std::fill(g.label.begin(), g.label.end(), label::kFuselage);
  std::fill(g.radius.begin(), g.radius.end(), r);
  return g;
}
}  // namespace

TEST(RadiusGuard, SmoothSkinPasses) {
  GridAssets g = ring(2.0f);
  for (int j = 0; j < 10; ++j) g.radius[g.geometry.index(3, j)] = 2.9f;  // 0.9 m: within the limit
  const RadiusGuard r = checkRadius(g);
  EXPECT_TRUE(r.ok());
  EXPECT_NEAR(r.max_jump, 0.9, 1e-6);
  EXPECT_TRUE(r.warning().empty());
}

TEST(RadiusGuard, AWingInTheSkinIsFoundWhereItIs) {
  GridAssets g = ring(2.0f);
  g.radius[g.geometry.index(5, 4)] = 9.0f;
  g.radius[g.geometry.index(5, 5)] = 12.0f;
  const RadiusGuard r = checkRadius(g);
  EXPECT_EQ(r.suspect_cells, 2u);
  EXPECT_EQ(r.jump_pairs, 7u);  // 3 skin neighbours of each cell, and the pair between them
  EXPECT_NEAR(r.max_jump, 10.0, 1e-6);
  EXPECT_NEAR(r.theta_lo_deg, g.geometry.theta(5) * 180 / M_PI, 1e-9);
  EXPECT_NEAR(r.z_lo, g.geometry.axial(4), 1e-9);
  EXPECT_NEAR(r.z_hi, g.geometry.axial(5), 1e-9);
  EXPECT_NE(r.warning().find("--segment"), std::string::npos);
}

TEST(RadiusGuard, SeesAcrossTheSeamAndIgnoresObstacles) {
  GridAssets g = ring(2.0f);
  g.radius[g.geometry.index(0, 2)] = 5.0f;  // row 0 touches row 19
  EXPECT_EQ(checkRadius(g).jump_pairs, 4u);
  g.label[g.geometry.index(0, 2)] = label::kWing;  // an obstacle: the robot never drives there
  EXPECT_TRUE(checkRadius(g).ok());
}
