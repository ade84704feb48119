#include "climbcover/coverage/skin_samples.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "climbcover/core/error.hpp"
#include "coverage_test_util.hpp"

namespace climbcover::coverage {
namespace {
using testing::Hatch;
using testing::revolution;

TEST(SkinSamples, CylinderAreaIsExactAndStrataRespectTheSpacing) {
  const double r = 1.5;
  const GridAssets a = revolution(60, 20, 0.2, [&](double) { return r; });
  const SkinSamples s = skinFromGrid(a, {0.03, 1});
  EXPECT_NEAR(s.area(), 2 * M_PI * r * 4.0, 1e-4 * s.area());
  ASSERT_EQ(s.cell_begin.size(), a.geometry.cells() + 1);
  // Each stratum is at most `spacing` on the skin either way.
  for (std::size_t c = 0; c < a.geometry.cells(); ++c) {
    const auto l = s.lattice[c];
    EXPECT_LE(r * a.geometry.dtheta / l.n_theta, 0.03 + 1e-12);
    EXPECT_LE(a.geometry.dz / l.n_axial, 0.03 + 1e-12);
    EXPECT_EQ(s.cell_begin[c + 1] - s.cell_begin[c], std::uint32_t(l.n_theta) * l.n_axial);
  }
  for (std::size_t n = 0; n < s.size(); ++n) {
    const SkinSample& p = s.samples[n];
    const GridGeometry& g = a.geometry;
    const std::size_t c = s.cellOf(n);
    EXPECT_EQ(g.index(g.rowOf(p.theta), g.colOf(p.axial)), c) << n;
    const Cylindrical cyl = a.frame.toCylindrical(p.position.cast<double>());
    EXPECT_NEAR(cyl.rho, r, 1e-5);
    EXPECT_NEAR(p.normal.cast<double>().dot(a.frame.radial(p.theta)), 1.0, 1e-5);
  }
}

TEST(SkinSamples, ConeAreaFollowsTheSlope) {
  // R linear in z between the first and last cell centres (flat half cells
  // beyond them, where the grid has no neighbour): slant area, not dz area.
  const double r0 = 0.5, k = 0.4, dz = 0.25;
  const int j_max = 16;
  const auto radius = [&](double z) { return r0 + k * z; };
  const GridAssets a = revolution(48, j_max, dz, radius);
  const SkinSamples s = skinFromGrid(a, {0.02, 3});
  const double za = dz / 2, zb = (j_max - 0.5) * dz;
  const double cone = M_PI * (radius(za) + radius(zb)) * (zb - za) * std::sqrt(1 + k * k);
  const double ends = 2 * M_PI * (radius(za) + radius(zb)) * dz / 2;
  EXPECT_NEAR(s.area(), cone + ends, 1e-4 * (cone + ends));
  EXPECT_GT(s.area(), 2 * M_PI * radius(j_max * dz / 2) * j_max * dz * 1.05);  // what dz alone would give, less 5 %
}

TEST(SkinSamples, OnlyTraversableCellsAreSkin) {
  const double r = 1.0;
  const Hatch h{-0.5, 0.5, 1.0, 2.0};
  const GridAssets a = revolution(100, 30, 0.1, [&](double) { return r; }, &h);
  const SkinSamples s = skinFromGrid(a, {0.02, 1});
  std::size_t hatch_cells = 0;
  for (LabelId l : a.label) hatch_cells += l == label::kHatch;
  const double cell_area = r * a.geometry.dtheta * a.geometry.dz;
  EXPECT_NEAR(s.area(), 2 * M_PI * r * 3.0 - hatch_cells * cell_area, 1e-4 * s.area());
  for (const SkinSample& p : s.samples) EXPECT_EQ(p.label, label::kFuselage);
}

TEST(SkinSamples, SameSeedSameSamplesAnotherSeedMovesThem) {
  const GridAssets a = revolution(20, 8, 0.2, [](double z) { return 1 + 0.1 * z; });
  const SkinSamples s1 = skinFromGrid(a, {0.05, 7}), s2 = skinFromGrid(a, {0.05, 7}), s3 = skinFromGrid(a, {0.05, 8});
  ASSERT_EQ(s1.size(), s2.size());
  ASSERT_EQ(s1.size(), s3.size());
  std::size_t moved = 0;
  for (std::size_t n = 0; n < s1.size(); ++n) {
    EXPECT_EQ(s1.samples[n].position, s2.samples[n].position);
    moved += s1.samples[n].position != s3.samples[n].position;
  }
  EXPECT_EQ(moved, s1.size());
  EXPECT_NEAR(s1.area(), s3.area(), 1e-3 * s1.area());
}

TEST(SkinSamples, RefusesANonPositiveSpacing) {
  const GridAssets a = revolution(8, 4, 0.2, [](double) { return 1.0; });
  for (double bad : {0.0, -1.0, double(NAN)}) {
    try {
      skinFromGrid(a, {bad, 1});
      FAIL() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--spacing"), std::string::npos);
    }
  }
}

TEST(SkinSamples, GridSurfaceInterpolatesBetweenCentres) {
  const auto radius = [](double z) { return 2 + 0.5 * z; };
  const GridAssets a = revolution(36, 10, 0.2, radius);
  for (double z : {0.15, 0.3, 0.55, 1.2, 1.85}) {
    const SurfacePoint p = gridSurface(a, 0.3, z);
    EXPECT_NEAR(p.rho, radius(z), 1e-6) << z;
    EXPECT_NEAR(p.drho_dz, 0.5, 1e-5) << z;
    EXPECT_NEAR(p.drho_dtheta, 0, 1e-5) << z;
  }
  EXPECT_TRUE(std::isnan(gridSurface(a, 0, -1).rho));
}

}  // namespace
}  // namespace climbcover::coverage
