#include "climbcover/coverage/skin_samples.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <set>

#include "climbcover/core/error.hpp"
#include "coverage_test_util.hpp"

namespace climbcover::skin {
namespace {
using testing::Hatch;
using testing::revolution;

// The sampling as it was before it was made cheaper (issue 15), kept as the
// oracle: skinFromGrid must give the same lattice, cell_begin and samples
// bit for bit, so that plan.json's expected coverage stays byte-identical.
namespace reference {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
struct Stencil {
  int i = 0, j = 0, in = 0, jn = 0;
  double a = 0, b = 0, sa = 1, sb = 1;
};
double radiusAt(const GridAssets& a, int i, int j) {
  const float r = a.radius[a.geometry.index(i, j)];
  return std::isfinite(r) ? double(r) : kNaN;
}
Stencil stencil(const GridGeometry& g, double theta, double axial) {
  Stencil s;
  const double fu = (theta - g.theta_min) / g.dtheta;
  const double fl = std::floor(fu);
  s.i = g.wrapRow(int(fl));
  const double u = fu - fl;
  s.j = std::clamp(int(std::floor((axial - g.z_min) / g.dz)), 0, g.j_max - 1);
  const double v = (axial - g.z_min) / g.dz - s.j;
  s.sa = u < 0.5 ? -1 : 1;
  s.a = std::abs(u - 0.5);
  s.in = g.wrapRow(s.i + int(s.sa));
  s.sb = v < 0.5 ? -1 : 1;
  s.b = std::min(std::abs(v - 0.5), 0.5);
  s.jn = s.j + int(s.sb);
  if (s.jn < 0 || s.jn >= g.j_max) s.jn = s.j;
  return s;
}
SurfacePoint evaluate(const GridAssets& as, const Stencil& s) {
  const GridGeometry& g = as.geometry;
  const double r00 = radiusAt(as, s.i, s.j);
  if (!std::isfinite(r00)) return {kNaN, kNaN, kNaN};
  double r10 = radiusAt(as, s.in, s.j), r01 = radiusAt(as, s.i, s.jn), r11 = radiusAt(as, s.in, s.jn);
  if (!std::isfinite(r10)) r10 = r00;
  if (!std::isfinite(r01)) r01 = r00;
  if (!std::isfinite(r11)) r11 = r10 + r01 - r00;
  const double a = s.a, b = s.b;
  SurfacePoint p;
  p.rho = (1 - a) * (1 - b) * r00 + a * (1 - b) * r10 + (1 - a) * b * r01 + a * b * r11;
  p.drho_dtheta = s.sa * ((1 - b) * (r10 - r00) + b * (r11 - r01)) / g.dtheta;
  p.drho_dz = s.jn == s.j ? 0 : s.sb * ((1 - a) * (r01 - r00) + a * (r11 - r10)) / g.dz;
  return p;
}
SkinSamples::Lattice cellLattice(const GridAssets& assets, std::size_t c, double spacing) {
  const GridGeometry& g = assets.geometry;
  if (!assets.labels.traversable(assets.label[c]) || !std::isfinite(assets.radius[c])) return {};
  const CellIndex ci = g.cell(c);
  double len_theta = 0, len_z = 0;
  for (const double fu : {0.25, 0.75})
    for (const double fv : {0.25, 0.75}) {
      const SurfacePoint p =
          evaluate(assets, stencil(g, g.theta_min + (ci.i + fu) * g.dtheta, g.z_min + (ci.j + fv) * g.dz));
      len_theta = std::max(len_theta, std::hypot(p.rho, p.drho_dtheta) * g.dtheta);
      len_z = std::max(len_z, std::hypot(1.0, p.drho_dz) * g.dz);
    }
  const auto strata = [&](double len) {
    return std::uint16_t(std::clamp(int(std::ceil(len / spacing - 1e-9)), 1, 4096));
  };
  return {strata(len_theta), strata(len_z)};
}
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
std::pair<double, double> jitter(std::uint64_t seed, std::size_t group, std::size_t k) {
  const std::uint64_t h = splitmix64(splitmix64(seed ^ (std::uint64_t(group) * 0xD6E8FEB86659FD93ull)) + k);
  const double scale = 1.0 / double(std::uint64_t(1) << 32);
  return {double(h >> 32) * scale, double(h & 0xFFFFFFFFull) * scale};
}
// theta, axial, area, label (what plan.json's expected coverage uses).
SkinSamples skinFromGrid(const GridAssets& assets, double spacing, std::uint64_t seed) {
  const GridGeometry& g = assets.geometry;
  SkinSamples skin;
  skin.lattice.assign(g.cells(), {});
  skin.cell_begin.assign(g.cells() + 1, 0);
  std::size_t total = 0;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    skin.cell_begin[c] = std::uint32_t(total);
    skin.lattice[c] = cellLattice(assets, c, spacing);
    total += std::size_t(skin.lattice[c].n_theta) * skin.lattice[c].n_axial;
  }
  skin.cell_begin[g.cells()] = std::uint32_t(total);
  skin.samples.resize(total);
  double rho_max = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t c = g.index(i, j);
      const SkinSamples::Lattice l = skin.lattice[c];
      std::size_t k = skin.cell_begin[c];
      const double dt = g.dtheta / l.n_theta, dz = g.dz / l.n_axial;
      for (int a = 0; a < l.n_theta; ++a)
        for (int b = 0; b < l.n_axial; ++b, ++k) {
          const auto [xu, xv] = jitter(seed, c, std::size_t(a) * l.n_axial + b);
          const double theta = g.theta_min + i * g.dtheta + (a + xu) * dt;
          const double axial = g.z_min + j * g.dz + (b + xv) * dz;
          const SurfacePoint p = evaluate(assets, stencil(g, theta, axial));
          SkinSample& s = skin.samples[k];
          const double da = std::sqrt(p.rho * p.rho * (1 + p.drho_dz * p.drho_dz) + p.drho_dtheta * p.drho_dtheta);
          s.area = float(da * dt * dz);
          s.theta = float(theta);
          s.axial = float(axial);
          s.label = assets.label[c];
          rho_max = std::max(rho_max, p.rho);
        }
    }
  skin.rho_max = rho_max;
  return skin;
}
}  // namespace reference

template <typename T>
std::uint64_t bits(T x) {
  std::uint64_t u = 0;
  std::memcpy(&u, &x, sizeof x);
  return u;
}

void expectSameAsReference(const GridAssets& a, double spacing, std::uint64_t seed, const std::string& what) {
  SCOPED_TRACE(what + " spacing " + std::to_string(spacing));
  const SkinSamples r = reference::skinFromGrid(a, spacing, seed);
  for (const bool points : {false, true}) {
    SkinSamplingSettings set{spacing, seed};
    set.surface_points = points;
    set.parallel = !points;
    const SkinSamples s = skinFromGrid(a, set);
    ASSERT_EQ(s.cell_begin, r.cell_begin);
    ASSERT_EQ(s.lattice.size(), r.lattice.size());
    for (std::size_t c = 0; c < r.lattice.size(); ++c) {
      ASSERT_EQ(s.lattice[c].n_theta, r.lattice[c].n_theta) << c;
      ASSERT_EQ(s.lattice[c].n_axial, r.lattice[c].n_axial) << c;
      ASSERT_EQ(cellLattice(a, c, spacing).n_theta, r.lattice[c].n_theta) << c;
      ASSERT_EQ(cellLattice(a, c, spacing).n_axial, r.lattice[c].n_axial) << c;
    }
    ASSERT_EQ(s.size(), r.size());
    EXPECT_EQ(bits(s.rho_max), bits(r.rho_max));
    std::size_t differ = 0;
    for (std::size_t n = 0; n < r.size(); ++n) {
      const SkinSample &p = s.samples[n], &q = r.samples[n];
      differ += bits(p.theta) != bits(q.theta) || bits(p.axial) != bits(q.axial) || bits(p.area) != bits(q.area) ||
                p.label != q.label;
    }
    EXPECT_EQ(differ, 0u) << "of " << r.size() << (points ? " (with points)" : "");
  }
}

TEST(SkinSamples, GivesTheReferenceSamplesBitForBit) {
  const Hatch h{-0.5, 0.5, 1.0, 2.0};
  const GridAssets hatch = revolution(100, 30, 0.1, [](double z) { return 1.0 + 0.05 * std::sin(3 * z); }, &h);
  const GridAssets cone = revolution(48, 16, 0.25, [](double z) { return 0.5 + 0.4 * z; });
  GridAssets holes = revolution(64, 24, 0.15, [](double z) { return 2.0 - 0.3 * z + 0.02 * z * z; }, &h);
  for (std::size_t c = 0; c < holes.radius.size(); c += 7) holes.radius[c] = NAN;   // holes, beside skin
  for (int j = 0; j < holes.geometry.j_max; ++j) holes.radius[holes.geometry.index(5, j)] = NAN;  // a slit
  for (double spacing : {0.01, 0.02, 0.05, 0.1, 0.2}) {
    expectSameAsReference(hatch, spacing, 1, "hatch");
    expectSameAsReference(cone, spacing, 3, "cone");
    expectSameAsReference(holes, spacing, 9, "holes");
  }
  // Strata on cell edges: spacings that divide the cell exactly (dtheta =
  // 2 pi / 32 at R = 1, dz = 0.125), so many samples lie near the edges
  // where the floor of the fractional index may fall in a neighbour.
  const GridAssets edges = revolution(32, 8, 0.125, [](double z) { return 1.0 + 0.25 * z; }, &h);
  for (double spacing : {0.125, 0.0625, 2 * M_PI / 32, 0.03125}) expectSameAsReference(edges, spacing, 5, "edges");
}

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
}  // namespace climbcover::skin
