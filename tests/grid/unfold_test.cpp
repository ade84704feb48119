// End-to-end unfolding of synthetic labelled clouds: the paper's rule, the
// seam, invariance, footprints of attached parts, holes and the settings.
#include "climbcover/grid/unfold.hpp"

#include <gtest/gtest.h>

#include "../support/error_of.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>
#include <functional>
#include <random>
#include <set>
#include <string>

#include "climbcover/core/error.hpp"
#include "climbcover/grid/axis_frame.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

using namespace climbcover;
using climbcover::test::errorOf;

namespace {

constexpr double kR = 2.82;            // fuselage radius, metres
constexpr double kDtheta = 2 * M_PI / 100;  // the default 3.6 degrees
constexpr double kDz = 0.24;
constexpr int kColumns = 42;           // 10.08 m

// Axis +z, up +y, so ex = +x and theta = atan2(y, x).
const CylFrame kZ({0, 0, 0}, {0, 0, 1}, {0, 1, 0});

void add(LabelledCloud& c, const CylFrame& f, double rho, double theta, double z, LabelId l) {
  c.points.push_back(f.toCartesian(rho, theta, z).cast<float>());
  c.labels.push_back(l);
  c.normals.push_back(f.radial(theta).cast<float>());
}

// A cylinder of radius kR exactly on the surface, sampled 3 x 3 per default
// cell at 0.2, 0.5 and 0.8 of the cell in theta and z (never near a cell
// border, so float noise cannot move a point to another cell), plus one ring
// at z = z0 that sets the grid's start. `keep` may drop points.
LabelledCloud cylinder(const CylFrame& f, double z0 = 0,
                       const std::function<bool(int i, int j)>& keep = nullptr) {
  LabelledCloud c;
  const double frac[3] = {0.2, 0.5, 0.8};
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j) {
      if (keep && !keep(i, j)) continue;
      for (double u : frac)
        for (double v : frac) add(c, f, kR, -M_PI + (i + u) * kDtheta, z0 + (j + v) * kDz, label::kFuselage);
    }
  for (int i = 0; i < 100; ++i) add(c, f, kR, -M_PI + (i + 0.5) * kDtheta, z0, label::kFuselage);
  return c;
}

// Axis-aligned box surface in the frame's Cartesian axes (ex, ey, ez)
// sampled every `step` metres on its six faces.
void box(LabelledCloud& c, const CylFrame& f, Eigen::Vector3d lo, Eigen::Vector3d hi, double step, LabelId l) {
  for (int axis = 0; axis < 3; ++axis)
    for (double side : {lo[axis], hi[axis]}) {
      const int a = (axis + 1) % 3, b = (axis + 2) % 3;
      const int na = int(std::ceil((hi[a] - lo[a]) / step)), nb = int(std::ceil((hi[b] - lo[b]) / step));
      for (int p = 0; p <= na; ++p)
        for (int q = 0; q <= nb; ++q) {
          Eigen::Vector3d x;
          x[axis] = side;
          x[a] = lo[a] + (hi[a] - lo[a]) * p / na;
          x[b] = lo[b] + (hi[b] - lo[b]) * q / nb;
          const Eigen::Vector3d world = f.origin() + x.x() * f.ex() + x.y() * f.ey() + x.z() * f.ez();
          c.points.push_back(world.cast<float>());
          c.labels.push_back(l);
          c.normals.push_back(Eigen::Vector3f::UnitX());
        }
    }
}

UnfoldResult run(const LabelledCloud& c, const CylFrame& f, UnfoldSettings s = {},
                 const LabelTable& t = LabelTable::paper()) {
  return unfold(c, f, t, s);
}

float radiusAt(const GridAssets& g, int i, int j) { return g.radius[g.geometry.index(i, j)]; }
LabelId labelAt(const GridAssets& g, int i, int j) { return g.label[g.geometry.index(i, j)]; }

// Angular distance between two angles, in [0, pi].
double angleBetween(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

}  // namespace

TEST(Unfold, CylinderUnfoldsToItsRadiusEverywhere) {
  const UnfoldResult r = run(cylinder(kZ), kZ);
  const GridAssets& g = r.grid;
  EXPECT_EQ(g.geometry.i_max, 100);
  EXPECT_EQ(g.geometry.j_max, kColumns);
  EXPECT_NEAR(g.geometry.theta_min, -M_PI, 1e-15);
  EXPECT_EQ(g.geometry.z_min, 0.0);
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j) {
      ASSERT_EQ(labelAt(g, i, j), label::kFuselage);
      ASSERT_NEAR(radiusAt(g, i, j), kR, 1e-6) << i << " " << j;
      // N: the normal of a point of the cell, radial within the cell's size.
      ASSERT_LT(std::acos(std::min(1.0, g.normalAt(i, j).dot(kZ.radial(g.geometry.theta(i))))), kDtheta);
    }
  EXPECT_EQ(r.report.cells_per_label[label::kFuselage], 4200u);
  EXPECT_EQ(r.report.holes_filled + r.report.holes_left_empty, 0u);
  EXPECT_EQ(r.report.points_outside_extent, 0u);
  EXPECT_NEAR(r.report.attach_tol, std::max(kDz, kR * kDtheta), 1e-6);
}

TEST(Unfold, BumpOnTopAppearsAtThetaHalfPi) {
  LabelledCloud c = cylinder(kZ);
  for (int p = -4; p <= 4; ++p)
    for (int q = 0; q <= 8; ++q) add(c, kZ, kR + 0.1, M_PI / 2 + 0.005 * p, 5.0 + 0.05 * q, label::kFuselage);
  const GridAssets g = run(c, kZ).grid;
  std::set<int> rows, cols;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j)
      if (radiusAt(g, i, j) > kR + 0.05) {
        rows.insert(i);
        cols.insert(j);
        EXPECT_NEAR(radiusAt(g, i, j), kR + 0.1, 1e-6);
        EXPECT_LT(angleBetween(g.geometry.theta(i), M_PI / 2), kDtheta);
      }
  EXPECT_EQ(rows, (std::set<int>{74, 75}));  // pi/2 is the border of rows 74 and 75
  EXPECT_EQ(cols, (std::set<int>{20, 21, 22}));  // z in [5.0, 5.4]
}

TEST(Unfold, BumpOnTheSeamAppearsInTheFirstAndLastRowsOnly) {
  LabelledCloud c = cylinder(kZ);
  for (int p = -4; p <= 4; ++p)
    for (int q = 0; q <= 4; ++q) add(c, kZ, kR + 0.1, M_PI + 0.005 * p, 4.85 + 0.035 * q, label::kFuselage);
  const GridAssets g = run(c, kZ).grid;
  std::set<std::pair<int, int>> bump;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j)
      if (radiusAt(g, i, j) > kR + 0.05) bump.insert({i, j});
  EXPECT_EQ(bump, (std::set<std::pair<int, int>>{{0, 20}, {99, 20}}));

  // Moving the seam to 90 degrees moves the discontinuity away from the bump.
  UnfoldSettings s;
  s.seam_deg = 90;
  const GridAssets h = run(c, kZ, s).grid;
  EXPECT_NEAR(h.geometry.theta_min, M_PI / 2 - 2 * M_PI, 1e-12);
  bump.clear();
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j)
      if (radiusAt(h, i, j) > kR + 0.05) bump.insert({i, j});
  EXPECT_EQ(bump, (std::set<std::pair<int, int>>{{24, 20}, {25, 20}}));
}

TEST(Unfold, RigidMotionWithAutoAxisGivesTheSameGrid) {
  // An aircraft along +x with its nose at the low end.
  const CylFrame f0({1, 2, 3}, {1, 0, 0}, {0, 1, 0});
  LabelledCloud a = cylinder(f0);
  for (int i = 0; i < 100; ++i)
    for (int m = 1; m <= 8; ++m) add(a, f0, kR * (1 - m / 9.0), i * kDtheta, -0.25 * m, label::kNose);
  a.points.push_back(f0.toCartesian(kR + 0.15, 0.3, 4.0).cast<float>());  // a bump, to see theta too
  a.labels.push_back(label::kWindow);
  a.normals.push_back(Eigen::Vector3f::UnitX());

  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Matrix3d q = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                                .toRotationMatrix();
  const Eigen::Vector3d t(17.5, -6.25, 9.0);
  LabelledCloud b = a;
  for (auto& p : b.points) p = (q * p.cast<double>() + t).cast<float>();
  for (auto& n : b.normals) n = (q * n.cast<double>()).cast<float>();

  const CylFrame fa = chooseFrame(a, LabelTable::paper(), {});
  EXPECT_NEAR((fa.ez() - Eigen::Vector3d::UnitX()).norm(), 0, 1e-6);  // nose to tail
  FrameSettings moved;
  moved.up = q * Eigen::Vector3d::UnitY();  // the same up, in the moved coordinates
  const CylFrame fb = chooseFrame(b, LabelTable::paper(), moved);
  EXPECT_NEAR((fb.ez() - q * fa.ez()).norm(), 0, 1e-5);

  const GridAssets ga = run(a, fa).grid, gb = run(b, fb).grid;
  ASSERT_EQ(ga.geometry.i_max, gb.geometry.i_max);
  ASSERT_EQ(ga.geometry.j_max, gb.geometry.j_max);
  EXPECT_NEAR(ga.geometry.z_min, gb.geometry.z_min, 1e-4);
  EXPECT_EQ(ga.label, gb.label);
  for (std::size_t k = 0; k < ga.radius.size(); ++k) ASSERT_NEAR(ga.radius[k], gb.radius[k], 1e-4) << k;
  // Normals move with the cloud.
  for (int k : {0, 1234, 4199})
    EXPECT_NEAR((q * ga.normalAt(k / kColumns, k % kColumns) - gb.normalAt(k / kColumns, k % kColumns)).norm(), 0,
                1e-5);
  EXPECT_EQ(std::count(ga.label.begin(), ga.label.end(), label::kWindow), 1);
}

TEST(Unfold, TieInRadiusIsBrokenByTheCellsMajority) {
  LabelledCloud c = cylinder(kZ);
  // Cell (30, 10): window and fuselage share the largest radius; the cell's
  // other points are fuselage, so fuselage wins.
  const double t30 = -M_PI + 30.5 * kDtheta, z10 = 10.5 * kDz;
  add(c, kZ, kR + 0.05, t30, z10, label::kWindow);
  add(c, kZ, kR + 0.05, t30, z10, label::kFuselage);
  // Cell (60, 10): the same tie, but the cell holds more window points.
  const double t60 = -M_PI + 60.5 * kDtheta;
  add(c, kZ, kR + 0.05, t60, z10, label::kWindow);
  add(c, kZ, kR + 0.05, t60, z10, label::kFuselage);
  for (int k = 0; k < 12; ++k) add(c, kZ, kR - 0.01, t60 + 0.001 * (k - 6), z10, label::kWindow);
  const GridAssets g = run(c, kZ).grid;
  EXPECT_EQ(labelAt(g, 30, 10), label::kFuselage);
  EXPECT_EQ(labelAt(g, 60, 10), label::kWindow);
  EXPECT_NEAR(radiusAt(g, 60, 10), kR + 0.05, 1e-6);
  // The obstacle tie-break does not change a fuselage/window tie (both traversable).
  UnfoldSettings s;
  s.tie_break = TieBreak::kObstacle;
  EXPECT_EQ(labelAt(run(c, kZ, s).grid, 30, 10), label::kFuselage);
}

TEST(Unfold, BoxWingLeavesOnlyItsFootprintFilledInside) {
  // A wing box through the fuselage, out 8 m on both sides (theta 0 and pi,
  // the left root straddling the seam), 1.6 m thick, chord z in [3, 5].
  const double h = 0.8, za = 3.0, zb = 5.0;
  LabelledCloud c = cylinder(kZ);
  box(c, kZ, {-8, -h, za}, {8, h, zb}, 0.03, label::kWing);
  const UnfoldResult r = run(c, kZ);
  const GridAssets& g = r.grid;
  const double root = std::asin(h / kR);  // the outline's half-angle
  int inside = 0, outside = 0;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j) {
      // The fuselage is sampled under the wing: R is the skin everywhere.
      ASSERT_NEAR(radiusAt(g, i, j), kR, 1e-6) << i << " " << j;
      const double lo = -M_PI + i * kDtheta, hi = lo + kDtheta;  // the row's theta range
      const double z_lo = j * kDz, z_hi = z_lo + kDz;
      const bool cols_in = z_lo > za && z_hi < zb;
      const bool cols_out = z_hi < za || z_lo > zb;
      // Distance of the row's range from either root's centre line (0 or pi).
      const double near = std::min({angleBetween(lo, 0), angleBetween(hi, 0), angleBetween(lo, M_PI),
                                    angleBetween(hi, M_PI)});
      const double far = std::min(std::max(angleBetween(lo, 0), angleBetween(hi, 0)),
                                  std::max(angleBetween(lo, M_PI), angleBetween(hi, M_PI)));
      const bool rows_in = far < root;                // strictly inside the outline
      const bool rows_out = near > root + kDtheta;    // beyond the footprint's band
      if (cols_in && rows_in) {
        EXPECT_EQ(labelAt(g, i, j), label::kWing) << i << " " << j;
        ++inside;
      }
      if (cols_out || rows_out) {
        EXPECT_EQ(labelAt(g, i, j), label::kFuselage) << i << " " << j;
        ++outside;
      }
    }
  EXPECT_EQ(inside, 2 * 8 * 7);  // 8 rows x 7 columns per root
  EXPECT_GT(outside, 3500);
  EXPECT_GT(r.report.footprint_cells, 0u);
  EXPECT_GT(r.report.enclosed_cells_filled, 0u);
  EXPECT_GT(r.report.points_off_skin, 10000u);  // the wing beyond its root
  EXPECT_GT(r.report.points_under_skin, 1000u);  // the wing box inside the fuselage
}

TEST(Unfold, WingRootWithoutSkinUnderIt) {
  // Real meshes often have no fuselage skin under the wing root: the
  // footprint outline then encloses empty cells, which must take the wing's
  // label rather than stay empty, and no traversable cell may lack R.
  const double h = 0.8, za = 3.0, zb = 5.0, root = std::asin(h / kR);
  LabelledCloud c = cylinder(kZ, 0, [&](int i, int j) {
    const double t = -M_PI + (i + 0.5) * kDtheta, z = (j + 0.5) * kDz;
    return !(z > za && z < zb && (angleBetween(t, 0) < root || angleBetween(t, M_PI) < root));
  });
  box(c, kZ, {-8, -h, za}, {8, h, zb}, 0.03, label::kWing);
  const UnfoldResult r = run(c, kZ);
  const GridAssets& g = r.grid;
  EXPECT_EQ(r.report.cells_per_label[label::kEmpty], 0u);
  for (int j = 13; j <= 19; ++j)
    for (int i : {47, 50, 52, 97, 0, 2}) EXPECT_EQ(labelAt(g, i, j), label::kWing) << i << " " << j;
  for (std::size_t k = 0; k < g.geometry.cells(); ++k)
    if (g.labels.traversable(g.label[k])) {
      ASSERT_TRUE(std::isfinite(g.radius[k])) << k;
    }
}

TEST(Unfold, EngineOnAPylonNeverAppearsThePylonsFootprintDoes) {
  // A rear-mounted engine: pylon from the fuselage at theta = 30 degrees,
  // nacelle 0.9 m off the skin. "pylon" is a rule-defined attached label.
  LabelTable t = LabelTable::paper();
  const LabelId pylon = t.nextFreeId("test");
  t.add({pylon, "pylon", {200, 100, 50}, false, true}, "test");
  const double phi = M_PI / 6;
  const CylFrame local({0, 0, 0}, {0, 0, 1}, kZ.radial(phi + M_PI / 2));  // ex = radial at phi
  LabelledCloud c = cylinder(kZ);
  box(c, local, {kR - 0.3, -0.15, 6.0}, {kR + 0.9, 0.15, 8.0}, 0.02, pylon);
  const double nacelle = 0.6, axis_u = kR + 0.9 + nacelle;
  for (int k = 0; k < 120; ++k)
    for (int m = 0; m <= 100; ++m) {
      const double a = 2 * M_PI * k / 120;
      const Eigen::Vector3d p = (axis_u + nacelle * std::cos(a)) * local.ex() + nacelle * std::sin(a) * local.ey() +
                                (5.0 + 0.04 * m) * local.ez();
      c.points.push_back(p.cast<float>());
      c.labels.push_back(label::kEngine);
      c.normals.push_back(Eigen::Vector3f::UnitX());
    }
  const UnfoldResult r = run(c, kZ, {}, t);
  const GridAssets& g = r.grid;
  EXPECT_EQ(r.report.cells_per_label[label::kEngine], 0u);
  EXPECT_GE(r.report.points_off_skin, 120u * 101u);  // every engine point
  EXPECT_GE(r.report.cells_per_label[pylon], 8u * 2u);
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j) {
      ASSERT_NEAR(radiusAt(g, i, j), kR, 1e-6);
      if (labelAt(g, i, j) != pylon) continue;
      EXPECT_LT(angleBetween(g.geometry.theta(i), phi), std::asin(0.15 / kR) + 1.5 * kDtheta) << i;
      EXPECT_GE(j, 24);  // z in [6, 8] = columns 25 to 33, one cell of tolerance
      EXPECT_LE(j, 34);
    }
}

TEST(Unfold, TTailKeepsTheFinRootDropsTheTailplane) {
  // A fin on top of the fuselage, and a horizontal tailplane on top of the
  // fin, 3 m above the skin and 8 m wide: it projects over a wide band of
  // theta but must not appear.
  const CylFrame up({0, 0, 0}, {0, 0, 1}, {-1, 0, 0});  // ex = +y: radial at the top
  LabelledCloud c = cylinder(kZ);
  box(c, up, {kR - 0.3, -0.2, 7.0}, {kR + 3.0, 0.2, 9.5}, 0.03, label::kRearStabilizer);
  box(c, up, {kR + 3.0, -4.0, 8.5}, {kR + 3.2, 4.0, 9.8}, 0.04, label::kRearStabilizer);
  const GridAssets g = run(c, kZ).grid;
  int fin = 0;
  for (int i = 0; i < 100; ++i)
    for (int j = 0; j < kColumns; ++j)
      if (labelAt(g, i, j) == label::kRearStabilizer) {
        ++fin;
        EXPECT_LT(angleBetween(g.geometry.theta(i), M_PI / 2), std::asin(0.2 / kR) + 1.5 * kDtheta) << i;
        EXPECT_GE(j, 28);
        EXPECT_LE(j, 40);
      }
  EXPECT_GE(fin, 10 * 2);
}

TEST(Unfold, HolesSmallFilledLargeLeftEmpty) {
  LabelledCloud c = cylinder(kZ, 0, [](int i, int j) {
    if (i == 30 && j == 20) return false;                          // one cell
    if (i >= 60 && i <= 69 && j >= 5 && j <= 14) return false;     // 10 x 10 cells
    return true;
  });
  const UnfoldResult r = run(c, kZ);
  const GridAssets& g = r.grid;
  EXPECT_EQ(r.report.holes_filled, 1u);
  EXPECT_EQ(r.report.holes_left_empty, 100u);
  EXPECT_EQ(labelAt(g, 30, 20), label::kFuselage);
  EXPECT_NEAR(radiusAt(g, 30, 20), kR, 1e-5);
  const Eigen::Vector3d n = g.normalAt(30, 20);
  EXPECT_NEAR(n.norm(), 1, 1e-5);
  EXPECT_LT(std::acos(std::min(1.0, n.dot(kZ.radial(g.geometry.theta(30))))), 0.5 * kDtheta);
  for (int i = 60; i <= 69; ++i)
    for (int j = 5; j <= 14; ++j) {
      EXPECT_EQ(labelAt(g, i, j), label::kEmpty);
      EXPECT_TRUE(std::isnan(radiusAt(g, i, j)));
    }
}

TEST(Unfold, ZRangeSetsTheGridsAxialExtent) {
  UnfoldSettings s;
  s.z_range = std::array<double, 2>{2.0, 5.0};
  const UnfoldResult r = run(cylinder(kZ), kZ, s);
  EXPECT_EQ(r.grid.geometry.z_min, 2.0);
  EXPECT_EQ(r.grid.geometry.j_max, 13);  // ceil(3 / 0.24)
  EXPECT_EQ(r.report.cells_per_label[label::kEmpty], 0u);
  // Points with z outside [2, 5]: those of rows' columns 0-7 and 21-41
  // (9 each) and the z = 0 ring; column 8 straddles 2.0: its points at
  // 0.2 of the cell (z = 1.968) are out as well.
  const std::size_t out = 100 * (8 * 9 + 3 + 21 * 9) + 100;
  EXPECT_EQ(r.report.points_outside_extent, out);
  EXPECT_EQ(r.report.points_total, cylinder(kZ).size());
}

TEST(Unfold, DthetaThatDoesNotDivide360StillClosesTheCircle) {
  UnfoldSettings s;
  s.dtheta_deg = 7;
  const GridGeometry g = makeGeometry(s, 0, 1);
  EXPECT_EQ(g.i_max, 51);
  EXPECT_NEAR(g.i_max * g.dtheta, 2 * M_PI, 1e-12);
  const UnfoldResult r = run(cylinder(kZ), kZ, s);
  EXPECT_EQ(r.report.cells_per_label[label::kEmpty], 0u);
  EXPECT_EQ(r.grid.geometry.i_max, 51);
}

TEST(Unfold, TooManyCellsIsRefusedBeforeAllocation) {
  UnfoldSettings s;
  s.dtheta_deg = 1e-4;  // 3.6 million rows
  s.dz = 1e-6;          // 10 million columns: 3.6e13 cells
  const auto start = std::chrono::steady_clock::now();
  const std::string msg = errorOf([&] { run(cylinder(kZ), kZ, s); });
  EXPECT_NE(msg.find("--max-cells"), std::string::npos) << msg;
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  // The limit is inclusive.
  UnfoldSettings t;
  t.max_cells = 100 * 42;
  EXPECT_NO_THROW(makeGeometry(t, 0, 42 * 0.24 - 0.01));
  t.max_cells = 100 * 42 - 1;
  EXPECT_THROW(makeGeometry(t, 0, 42 * 0.24 - 0.01), InputError);
}

TEST(Unfold, BadSettingsNameTheirOption) {
  const LabelledCloud c = cylinder(kZ);
  auto check = [&](UnfoldSettings s, const char* option) {
    const std::string msg = errorOf([&] { run(c, kZ, s); });
    EXPECT_NE(msg.find(option), std::string::npos) << option << ": " << msg;
  };
  UnfoldSettings s;
  s.dtheta_deg = 0;
  check(s, "--dtheta-deg");
  s = {};
  s.dtheta_deg = 200;
  check(s, "--dtheta-deg");
  s = {};
  s.dz = -1;
  check(s, "--dz");
  s = {};
  s.seam_deg = NAN;
  check(s, "--seam-deg");
  s = {};
  s.z_range = std::array<double, 2>{3, 3};
  check(s, "--z-range");
}

TEST(Unfold, UnknownLabelsAndMissingBodyAreInputErrors) {
  LabelledCloud c = cylinder(kZ);
  c.labels.back() = 77;
  EXPECT_NE(errorOf([&] { run(c, kZ); }).find("label 77"), std::string::npos);
  LabelledCloud wings = cylinder(kZ);
  for (auto& l : wings.labels) l = label::kWing;
  EXPECT_NE(errorOf([&] { run(wings, kZ); }).find("--z-range"), std::string::npos);
}

TEST(Unfold, ExactModeEntryPointSharesThePostProcessing) {
  // What the exact surface mode does: one sample per cell centre (here with
  // a cell missing), fed through unfoldSamples.
  UnfoldSettings s;
  const GridGeometry g = makeGeometry(s, 0, 1.0);
  PackedSamples p(g.cells());
  for (std::size_t k = 0; k < g.cells(); ++k) {
    if (k != g.index(7, 2)) p.push({float(kR), label::kFuselage, {0, 1, 0}});
    p.endCell();
  }
  const UnfoldResult r = unfoldSamples(p, kZ, g, LabelTable::paper(), s, 0.2);
  EXPECT_EQ(r.report.holes_filled, 1u);
  EXPECT_EQ(r.report.cells_per_label[label::kFuselage], g.cells());
  EXPECT_NEAR(radiusAt(r.grid, 7, 2), kR, 1e-6);
  EXPECT_EQ(r.grid.frame.ez(), kZ.ez());
}

TEST(Unfold, SameResultOnAnyNumberOfThreads) {
#ifndef _OPENMP
  GTEST_SKIP() << "built without OpenMP";
#else
  LabelledCloud c = cylinder(kZ, 0, [](int i, int j) { return (i * 7 + j * 3) % 11 != 0; });  // some holes
  box(c, kZ, {-8, -0.8, 3.0}, {8, 0.8, 5.0}, 0.03, label::kWing);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const UnfoldResult one = run(c, kZ);
  omp_set_num_threads(4);
  const UnfoldResult four = run(c, kZ);
  omp_set_num_threads(threads);
  EXPECT_EQ(one.grid.label, four.grid.label);
  ASSERT_EQ(one.grid.radius.size(), four.grid.radius.size());
  EXPECT_EQ(0, std::memcmp(one.grid.radius.data(), four.grid.radius.data(), one.grid.radius.size() * sizeof(float)));
  EXPECT_EQ(one.grid.normal, four.grid.normal);
  EXPECT_EQ(one.report.points_off_skin, four.report.points_off_skin);
  EXPECT_EQ(one.report.holes_filled, four.report.holes_filled);
  EXPECT_GT(one.report.holes_filled, 0u);
#endif
}
