// The R guard on hand-made grids: smooth skin passes, a step over the limit
// is found with its place, across the theta seam too; obstacles are ignored.
#include "climbcover/segment/radius_guard.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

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

// The skin model: R against its column's robust two-harmonic fit.
namespace {
// Distance from the axis to an ellipse (semi-axes a, b about (cx, cy), the
// axis inside it) along the ray at angle t: the exact R of such a section.
double ellipseR(double t, double a, double b, double cx, double cy) {
  const double u = std::cos(t) / a, v = std::sin(t) / b, p = -cx / a, q = -cy / b;
  const double A = u * u + v * v, B = 2 * (u * p + v * q), C = p * p + q * q - 1;
  return (-B + std::sqrt(B * B - 4 * A * C)) / (2 * A);
}

// 100 rows x 40 columns, 0.25 m: a barrel that narrows to a nose and a tail
// cone (the section scaled by s(z), down to 15 %), off-centre and oval.
GridAssets barrel(double a, double b, double cx, double cy, double theta_min = -M_PI) {
  GridAssets g;
  g.resize(GridGeometry::ring(100, 40, 0.25, 0, theta_min));
  std::fill(g.label.begin(), g.label.end(), label::kFuselage);
  for (int j = 0; j < 40; ++j) {
    const double s = std::min({1.0, 0.15 + 0.17 * j, 0.15 + 0.17 * (39 - j)});
    for (int i = 0; i < 100; ++i)
      g.radius[g.geometry.index(i, j)] = float(ellipseR(g.geometry.theta(i), s * a, s * b, s * cx, s * cy));
  }
  return g;
}

// A flat wing y = h (h < 0: below the axis), reaching out to |x| = span, on
// columns j0..j1: a ray that meets it nearer than the span reads the wing.
// Returns each cell's excess over the skin (0 where the skin is read).
std::vector<double> graftWing(GridAssets& g, double h, double span, int j0, int j1) {
  std::vector<double> excess(g.geometry.cells(), 0);
  for (int i = 0; i < g.geometry.i_max; ++i) {
    const double t = g.geometry.theta(i);
    if (std::sin(t) >= 0) continue;
    const double hit = h / std::sin(t);
    if (std::abs(hit * std::cos(t)) > span) continue;
    for (int j = j0; j <= j1; ++j) {
      const std::size_t c = g.geometry.index(i, j);
      if (hit > g.radius[c]) excess[c] = hit - g.radius[c], g.radius[c] = float(hit);
    }
  }
  return excess;
}

// Checks the flags against the grafted excess: every cell well over the
// limit is flagged, no untouched skin cell is, and the ranges hold exactly
// the flagged cells.
void expectFlagsMatch(const GridAssets& g, const std::vector<double>& excess, const RadiusGuard& r, double margin) {
  const RadiusGuardSettings s;
  std::size_t must = 0;
  double zlo = 1e9, zhi = -1e9;
  for (std::size_t c = 0; c < excess.size(); ++c)
    if (excess[c] > s.max_deviation + margin) {
      ++must;
      zlo = std::min(zlo, g.geometry.axial(g.geometry.cell(c).j));
      zhi = std::max(zhi, g.geometry.axial(g.geometry.cell(c).j));
    }
  ASSERT_GT(must, 0u);
  EXPECT_GE(r.model_cells, must);
  std::size_t touched = 0;
  for (double e : excess) touched += e > 0;
  EXPECT_LE(r.suspect_cells, touched);  // only grafted cells
  EXPECT_LE(r.z_lo, zlo + 1e-9);
  EXPECT_GE(r.z_hi, zhi - 1e-9);
}
}  // namespace

TEST(RadiusGuard, ACylinderAndAnOffCentreEllipseFitTheModel) {
  for (const GridAssets& g : {barrel(2.0, 2.0, 0, 0), barrel(2.0, 2.5, 0.4, -0.5), barrel(3.0, 2.4, -0.6, 0.3)}) {
    const RadiusGuard r = checkRadius(g);
    EXPECT_TRUE(r.ok()) << r.warning();
    EXPECT_EQ(r.model_columns, 40u);  // nose and tail columns too: all cells, all octants
    EXPECT_LT(r.max_deviation, 0.25);  // two harmonics follow an off-centre oval closely
  }
}

TEST(RadiusGuard, AFlatWingGraftedIntoRIsOffTheModelWhereItIs) {
  GridAssets g = barrel(2.0, 2.2, 0.2, -0.3);
  const std::vector<double> excess = graftWing(g, -1.2, 9.0, 12, 27);
  const RadiusGuard r = checkRadius(g);
  EXPECT_FALSE(r.ok());
  expectFlagsMatch(g, excess, r, 0.5);
  EXPECT_NEAR(r.z_lo, g.geometry.axial(12), 1e-9);
  EXPECT_NEAR(r.z_hi, g.geometry.axial(27), 1e-9);
  // Both wing halves, below the axis: the arc runs round the bottom.
  EXPECT_LT(r.theta_lo_deg, -135);
  EXPECT_GT(r.theta_hi_deg, -45);
  EXPECT_LT(r.theta_hi_deg, 0);
  EXPECT_NE(r.warning().find("off the skin model"), std::string::npos);
}

TEST(RadiusGuard, AGradualSlopeUnderTheNeighbourLimitIsFoundByTheModel) {
  // A surface rising 0.5 m per cell in theta and z to 5 m above the skin:
  // no neighbour step reaches 1 m, the model sees it.
  GridAssets g = barrel(2.0, 2.0, 0, 0);
  std::vector<double> excess(g.geometry.cells(), 0);
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < 40; ++j) {
      const int d = std::abs(i - 20) + std::abs(j - 20);
      if (d >= 10) continue;
      excess[g.geometry.index(i, j)] = 0.5 * (10 - d);
      g.radius[g.geometry.index(i, j)] += float(0.5 * (10 - d));
    }
  const RadiusGuard r = checkRadius(g);
  EXPECT_EQ(r.jump_pairs, 0u);
  EXPECT_LE(r.max_jump, 0.5 + 1e-5);
  EXPECT_FALSE(r.ok());
  expectFlagsMatch(g, excess, r, 0.5);
  EXPECT_EQ(r.jump_cells, 0u);
  EXPECT_EQ(r.model_cells, r.suspect_cells);
  const double peak = g.geometry.theta(20) * 180 / M_PI, dt = g.geometry.dtheta * 180 / M_PI;
  EXPECT_LE(r.theta_lo_deg, peak - dt + 1e-9);
  EXPECT_GE(r.theta_hi_deg, peak + dt - 1e-9);
  EXPECT_GE(r.theta_lo_deg, peak - 6 * dt - 1e-9);  // the flags stay on the slope
  EXPECT_LE(r.theta_hi_deg, peak + 6 * dt + 1e-9);
}

TEST(RadiusGuard, ShiftingThetaChangesNothingSeamOnEitherSide) {
  // The same surface (a wing and a slope) unfolded with the seam elsewhere:
  // rows k.. of the shifted grid are rows 0.. of the first; at k = 20 and 75
  // the seam runs through the wing or the slope.
  GridAssets base = barrel(2.0, 2.3, 0.3, -0.2);
  graftWing(base, -1.0, 8.0, 10, 25);
  for (int j = 28; j < 34; ++j)
    for (int i = 40; i < 52; ++i) base.radius[base.geometry.index(i, j)] += float(0.4 * std::min(i - 39, 52 - i));
  const RadiusGuard r0 = checkRadius(base);
  ASSERT_FALSE(r0.ok());
  for (int k : {7, 20, 45, 75}) {
    const double dt = base.geometry.dtheta;
    GridAssets g = barrel(2.0, 2.3, 0.3, -0.2, -M_PI + k * dt);
    for (int i = 0; i < 100; ++i)
      for (int j = 0; j < 40; ++j) g.radius[g.geometry.index(i, j)] = base.radius[base.geometry.index((i + k) % 100, j)];
    for (int i = 0; i < 100; ++i) ASSERT_NEAR(std::remainder(g.geometry.theta(i) - base.geometry.theta((i + k) % 100), 2 * M_PI), 0, 1e-9);
    const RadiusGuard r = checkRadius(g);
    EXPECT_EQ(r.suspect_cells, r0.suspect_cells) << k;
    EXPECT_EQ(r.jump_pairs, r0.jump_pairs) << k;
    EXPECT_EQ(r.model_cells, r0.model_cells) << k;
    EXPECT_NEAR(r.max_deviation, r0.max_deviation, 1e-4) << k;
    EXPECT_NEAR(r.z_lo, r0.z_lo, 1e-9) << k;
    EXPECT_NEAR(r.z_hi, r0.z_hi, 1e-9) << k;
    EXPECT_NEAR(std::remainder(r.theta_lo_deg - r0.theta_lo_deg, 360.0), 0, 1e-6) << k;
    EXPECT_NEAR(r.theta_hi_deg - r.theta_lo_deg, r0.theta_hi_deg - r0.theta_lo_deg, 1e-6) << k;
  }
}
