// The interpolated surface: exact at cell centres, linear between them,
// continuous across the seam, blind to cells without surface.
#include "climbcover/track/surface.hpp"

#include <gtest/gtest.h>

#include "track_test_util.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(UnfoldedSurface, CellCentresAreTheWaypoints) {
  GridAssets a = cylinder(24, 10, 2.0);
  a.frame = CylFrame({1, 2, 3}, {0, 1, 1}, {0, 0, 1});
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 10; ++j) a.radius[a.geometry.index(i, j)] = float(2.0 + 0.01 * i + 0.02 * j);
  const track::UnfoldedSurface s(a);
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 10; ++j) {
      const Waypoint w = makeWaypoint(a, {i, j}, WaypointKind::inspect, 0);
      EXPECT_LT((s.point(a.geometry.theta(i), a.geometry.axial(j)) - w.position).norm(), 1e-12);
    }
}

TEST(UnfoldedSurface, LinearBetweenCentresAndWrappedAcrossTheSeam) {
  GridAssets a = cylinder(24, 10, 2.0);
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 10; ++j) a.radius[g.index(i, j)] = float(2.0 + 0.1 * j + (i == 0 ? 0.4 : 0.0));
  const track::UnfoldedSurface s(a);
  // Along z, a third of the way from column 3 to 4 (rows 5, 6 alike).
  EXPECT_NEAR(s.rho(g.theta(5) + 0.3 * g.dtheta, g.axial(3) + g.dz / 3), 2.3 + 0.1 / 3, 1e-6);
  // On the seam itself: half row 23, half row 0.
  EXPECT_NEAR(s.rho(g.theta_min, g.axial(2)), 2.2 + 0.2, 1e-6);
  EXPECT_NEAR(s.rho(g.theta_min + 2 * M_PI, g.axial(2)), 2.2 + 0.2, 1e-6);
  // Beyond the last column: clamped.
  EXPECT_NEAR(s.rho(g.theta(5), g.axial(9) + 1.0), 2.9, 1e-6);
}

TEST(UnfoldedSurface, CellsWithoutSurfaceAreLeftOut) {
  GridAssets a = cylinder(24, 10, 2.0);
  const GridGeometry& g = a.geometry;
  a.radius[g.index(5, 4)] = NAN;
  a.radius[g.index(6, 4)] = NAN;
  a.radius[g.index(5, 3)] = 3.0f;
  const track::UnfoldedSurface s(a);
  const double r = s.rho(g.theta(5) + 0.5 * g.dtheta, g.axial(3) + 0.5 * g.dz);
  EXPECT_NEAR(r, 2.5, 1e-6);  // the mean of 3.0 and 2.0, the NaN corners ignored
  EXPECT_TRUE(s.normal(g.theta(5) + 0.5 * g.dtheta, g.axial(3) + 0.5 * g.dz).allFinite());
}

TEST(UnfoldedSurface, HeadingsAreTangentAndCardinal) {
  const GridAssets a = cylinder(24, 10, 2.0);
  const track::UnfoldedSurface s(a);
  const double t = a.geometry.theta(14);  // a cell centre: there the normal is exactly radial
  EXPECT_LT((s.heading(t, 1.0, 0) - Eigen::Vector3d(-std::sin(t), std::cos(t), 0)).norm(), 1e-6);
  EXPECT_LT((s.heading(t, 1.0, M_PI / 2) - Eigen::Vector3d(0, 0, 1)).norm(), 1e-6);
  // Normals stored as floats: tangent to float precision.
  for (double psi = -3; psi < 3; psi += 0.25) EXPECT_NEAR(s.heading(t, 1.0, psi).dot(s.normal(t, 1.0)), 0, 1e-6);
}

TEST(UnfoldedSurface, HeadingsFollowTheSlopeOfR) {
  // A cone: R = 2 + 0.25 z. Heading +z climbs 0.25 m outwards per metre.
  GridAssets a = cylinder(24, 10, 2.0);
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 10; ++j) a.radius[a.geometry.index(i, j)] = float(2.0 + 0.25 * a.geometry.axial(j));
  const track::UnfoldedSurface s(a);
  const double t = a.geometry.theta(3), z = a.geometry.axial(4) + 0.05;
  const Eigen::Vector3d expected = (Eigen::Vector3d(0, 0, 1) + 0.25 * a.frame.radial(t)).normalized();
  EXPECT_LT((s.heading(t, z, M_PI / 2) - expected).norm(), 1e-6);
  // Along theta R does not change: the heading is the plain tangent.
  EXPECT_LT((s.heading(t, z, 0) - Eigen::Vector3d(-std::sin(t), std::cos(t), 0)).norm(), 1e-6);
  // The pose's x axis is that heading, its z axis orthogonal to it.
  const track::Pose p = s.pose(t, z, M_PI / 2);
  EXPECT_LT((p.xAxis() - expected).norm(), 1e-6);
  EXPECT_NEAR(p.zAxis().dot(p.xAxis()), 0, 1e-12);
  EXPECT_GT(p.zAxis().dot(a.frame.radial(t)), 0.9);
}

TEST(UnfoldedSurface, OnAConeTheArcFormulaRecoversTheHeadingThePaperFormulaDoesNot) {
  GridAssets a = cylinder(48, 10, 2.0);
  for (int i = 0; i < 48; ++i)
    for (int j = 0; j < 10; ++j) a.radius[a.geometry.index(i, j)] = float(2.0 + 0.25 * a.geometry.axial(j));
  const track::UnfoldedSurface paper(a, 0.01, track::ArcFormula::paper), arc(a, 0.01, track::ArcFormula::arc);
  const double z = a.geometry.axial(4) + 0.05;
  double worst_paper = 0, worst_arc = 0;
  for (int i = 0; i < 48; ++i)
    for (double psi = -3; psi < 3; psi += 0.2) {
      const track::Pose p = arc.pose(a.geometry.theta(i), z, psi);
      worst_arc = std::max(worst_arc, angleBetween(arc.planar().state(p).psi, psi));
      worst_paper = std::max(worst_paper, angleBetween(paper.planar().state(p).psi, psi));
    }
  EXPECT_LT(worst_arc, 0.01);
  EXPECT_GT(worst_paper, 0.3);  // slope 0.25 times theta up to pi: heading +z read as 38 degrees
}
