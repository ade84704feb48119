// Eq. (7): pose -> (theta, z, psi) -> pose, over whole grids, across the seam,
// and unchanged by a rigid motion of everything.
#include "climbcover/track/planar_state.hpp"

#include <gtest/gtest.h>

#include <random>

#include "climbcover/track/surface.hpp"
#include "../support/error_of.hpp"
#include "track_test_util.hpp"

using namespace climbcover;
using namespace climbcover::testing;
using track::PlanarFrame;
using track::PlanarState;

namespace {

const double kHeadings[] = {0, M_PI, M_PI / 2, -M_PI / 2};  // +theta, -theta, +z, -z

double rotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.inverse() * b).angle();
}

// Every cell and every cardinal heading: the state is the cell's (theta, z)
// and the heading, and the pose rebuilt from it is the same pose.
void roundTripWholeGrid(const GridAssets& a) {
  const track::UnfoldedSurface surface(a);
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j)
      for (double psi : kHeadings) {
        const track::Pose pose = surface.pose(g.theta(i), g.axial(j), psi);
        const PlanarState s = surface.planar().state(pose);
        ASSERT_NEAR(s.theta, g.theta(i), 1e-12) << i << "," << j;
        ASSERT_NEAR(s.z, g.axial(j), 1e-12) << i << "," << j;
        ASSERT_LT(angleBetween(s.psi, psi), 1e-9) << i << "," << j << " psi " << psi;
        ASSERT_NEAR(s.rho, a.radius[g.index(i, j)], 1e-6);
        const track::Pose back = surface.pose(s);
        ASSERT_LT((back.position - pose.position).norm(), 1e-9) << i << "," << j;
        ASSERT_LT(rotationAngle(back.orientation, pose.orientation), 1e-8) << i << "," << j << " psi " << psi;
      }
}

}  // namespace

TEST(PlanarState, RoundTripOverTheWholeGridAndCardinalHeadings) {
  GridAssets a = cylinder(48, 40, 2.5);
  a.frame = CylFrame({0.5, -1, 2}, {0, 0, 1}, {0, 1, 0});
  roundTripWholeGrid(a);
}

TEST(PlanarState, RoundTripWithTheSeamElsewhere) {
  // prepare --seam-deg 90: theta runs over [-pi/2, 3 pi/2); the state keeps that range.
  GridAssets a;
  a.resize(GridGeometry::ring(36, 12, 0.24, -1.0, -M_PI / 2));
  a.frame = CylFrame({0, 0, 0}, {1, 0, 0}, {0, 0, 1});
  for (int i = 0; i < 36; ++i)
    for (int j = 0; j < 12; ++j) {
      const std::size_t k = a.geometry.index(i, j);
      const Eigen::Vector3d n = a.frame.radial(a.geometry.theta(i));
      a.label[k] = label::kFuselage;
      a.radius[k] = 3.0f;
      for (int c = 0; c < 3; ++c) a.normal[3 * k + std::size_t(c)] = float(n[c]);
    }
  roundTripWholeGrid(a);
}

TEST(PlanarState, SeamAdjustmentOfTheta2) {
  EXPECT_DOUBLE_EQ(PlanarFrame::adjustAcrossSeam(3.0, -3.0), -3.0 + 2 * M_PI);
  EXPECT_DOUBLE_EQ(PlanarFrame::adjustAcrossSeam(-3.0, 3.0), 3.0 - 2 * M_PI);
  EXPECT_DOUBLE_EQ(PlanarFrame::adjustAcrossSeam(1.0, 2.0), 2.0);
  // Within [-2 pi, 2 pi] for every theta_1 in [-pi, pi) and theta_2 in (-pi, pi].
  for (double t1 = -M_PI; t1 < M_PI; t1 += 0.01)
    for (double t2 = -M_PI + 0.005; t2 <= M_PI; t2 += 0.01) {
      const double a = PlanarFrame::adjustAcrossSeam(t1, t2);
      ASSERT_LE(std::abs(a - t1), M_PI + 1e-12);
      ASSERT_LE(std::abs(a), 2 * M_PI);
    }
}

TEST(PlanarState, HeadingAcrossTheSeamIsNotFlipped) {
  // A robot a hair before the seam looking +theta has P2 beyond it (theta_2
  // near -pi while theta_1 is near +pi): without the adjustment psi would
  // come out near pi (backwards).
  const GridAssets a = cylinder(48, 40, 2.5);
  const track::UnfoldedSurface surface(a, 0.2);
  for (double eps : {1e-4, 0.05}) {
    const PlanarState before = surface.planar().state(surface.pose(M_PI - eps, 4.0, 0.0));
    EXPECT_NEAR(before.theta, M_PI - eps, 1e-12);
    EXPECT_LT(angleBetween(before.psi, 0.0), 1e-9) << eps;
    const PlanarState after = surface.planar().state(surface.pose(-M_PI + eps, 4.0, M_PI));
    EXPECT_NEAR(after.theta, -M_PI + eps, 1e-12);
    EXPECT_LT(angleBetween(after.psi, M_PI), 1e-9) << eps;
    const PlanarState diagonal = surface.planar().state(surface.pose(M_PI - eps, 4.0, 0.3));
    EXPECT_LT(angleBetween(diagonal.psi, 0.3), 0.05) << eps;
  }
}

TEST(PlanarState, ShortLeverKeepsDiagonalHeadingsTheUnitLeverDoesNot) {
  // The header's warning, measured: a 45 degree heading on a 2 m cylinder at
  // theta_1 = 3 rad through eq. (7) with the paper's 1 m vector and the default 1 cm.
  const GridAssets a = cylinder(48, 40, 2.0);
  const track::UnfoldedSurface unit(a, 1.0), short_lever(a);
  const track::Pose pose = unit.pose(3.0, 4.0, M_PI / 4);
  EXPECT_GT(angleBetween(unit.planar().state(pose).psi, M_PI / 4), 0.15);
  EXPECT_LT(angleBetween(short_lever.planar().state(pose).psi, M_PI / 4), 0.01);
  // Every heading, every row: the 1 cm lever stays within 0.01 rad.
  for (int i = 0; i < 48; ++i)
    for (double psi = -M_PI; psi < M_PI; psi += 0.1) {
      const PlanarState s = short_lever.planar().state(short_lever.pose(a.geometry.theta(i), 4.0, psi));
      ASSERT_LT(angleBetween(s.psi, psi), 0.01) << i << " " << psi;
    }
}

TEST(PlanarState, InvariantUnderARigidMotionOfFrameAndPose) {
  const GridAssets a = cylinder(48, 40, 2.5);
  const track::UnfoldedSurface surface(a);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::Quaterniond r = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d t(10 * u(rng), 10 * u(rng), 10 * u(rng));
    const CylFrame& f = a.frame;
    const PlanarFrame moved(CylFrame(r * f.origin() + t, r * f.ez(), r * f.ey()));
    for (int i = 0; i < 48; i += 3)
      for (double psi : {0.0, 0.7, M_PI / 2, -2.0, M_PI}) {
        const track::Pose p = surface.pose(a.geometry.theta(i), a.geometry.axial(7), psi);
        const PlanarState s = surface.planar().state(p);
        const PlanarState m = moved.state(r * p.position + t, r * p.orientation);
        ASSERT_NEAR(m.theta, s.theta, 1e-9);
        ASSERT_NEAR(m.z, s.z, 1e-9);
        ASSERT_LT(angleBetween(m.psi, s.psi), 1e-9);
        ASSERT_NEAR(m.rho, s.rho, 1e-9);
      }
  }
}

TEST(WaypointTarget, IsTheCellCentreAndItsRadius) {
  GridAssets a = cylinder(48, 40, 2.5);
  a.radius[a.geometry.index(7, 9)] = 2.25f;
  const track::WaypointTarget w = track::waypointTarget(a, {7, 9});
  EXPECT_DOUBLE_EQ(w.theta, -M_PI + 7.5 * a.geometry.dtheta);
  EXPECT_DOUBLE_EQ(w.z, 9.5 * 0.24);
  EXPECT_DOUBLE_EQ(w.rho, 2.25);
  a.radius[a.geometry.index(7, 9)] = NAN;
  EXPECT_NE(test::errorOf([&] { track::waypointTarget(a, {7, 9}); }).find("cell (7, 9)"), std::string::npos);
  EXPECT_NE(test::errorOf([&] { track::waypointTarget(a, {48, 0}); }).find("outside"), std::string::npos);
}
