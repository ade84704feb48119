// The skin model against analytic sections: an off-centre circle with a
// wing and a fin far out, an oval, and a rigid motion of the points.
#include "climbcover/segment/skin_model.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

using namespace climbcover;

namespace {
// A barrel of radius r about (cx, cy) along z, 0..len, every 2 cm around and
// 5 cm along, plus a wing (y = cy, |x - cx| out to 8 r) and a fin (x = cx, up to 3 r)
// along 40 % of it: far more wing points per slice than skin points.
std::vector<Eigen::Vector3d> aircraft(double r, double cx, double cy, double len, double oval = 1.0) {
  std::vector<Eigen::Vector3d> p;
  const int around = int(2 * M_PI * r / 0.02);
  for (double z = 0; z <= len; z += 0.05) {
    for (int k = 0; k < around; ++k) {
      const double a = 2 * M_PI * k / around;
      p.emplace_back(cx + r * std::cos(a), cy + oval * r * std::sin(a), z);
    }
    if (z > 0.3 * len && z < 0.7 * len)
      for (double x = r; x < 8 * r; x += 0.01) {
        p.emplace_back(cx + x, cy, z);
        p.emplace_back(cx - x, cy, z);
        p.emplace_back(cx, cy + oval * r + (x - r) * 3 / 7, z);
      }
  }
  return p;
}
const CylFrame kFrame({0, 0, 0}, {0, 0, 1}, {0, 1, 0});
}  // namespace

TEST(SkinModel, IgnoresWingAndFinAndFollowsAnOffCentreBarrel) {
  const auto pts = aircraft(2.0, 0.3, -0.2, 20.0);
  const SkinModel m = SkinModel::fit(pts, kFrame);
  ASSERT_TRUE(m.fitted());
  EXPECT_NEAR(m.maxRadius(), 2.0, 0.02);
  for (double z : {1.0, 10.0, 19.0})
    for (double a = 0; a < 2 * M_PI; a += 0.3)
      EXPECT_NEAR(m.distance({0.3 + 2.0 * std::cos(a), -0.2 + 2.0 * std::sin(a), z}), 0.0, 0.03) << z << " " << a;
  EXPECT_GT(m.distance({0.3 + 10.0, -0.2, 10.0}), 7.5);   // wing tip
  EXPECT_GT(m.distance({0.3, -0.2 + 4.5, 10.0}), 2.0);    // fin
  EXPECT_LT(m.distance({0.3, -0.2, 10.0}), -1.9);         // inside
}

TEST(SkinModel, FollowsAnOvalSection) {
  const SkinModel m = SkinModel::fit(aircraft(2.0, 0, 0, 20.0, 1.2), kFrame);
  ASSERT_TRUE(m.fitted());
  // The running median rounds the oval's flanks (the model there lies up to
  // 0.2 m outside the skin, which leaves the skin skin); it never cuts into
  // the skin by more than a few centimetres, which would make it appendage.
  for (double a = 0; a < 2 * M_PI; a += 0.25) {
    const double d = m.distance({2.0 * std::cos(a), 2.4 * std::sin(a), 5.0});
    EXPECT_LT(d, 0.05) << a;
    EXPECT_GT(d, -0.2) << a;
  }
  EXPECT_NEAR(m.radiusAt(M_PI / 2, 5.0), 2.4, 0.08);
  EXPECT_NEAR(m.radiusAt(0, 5.0), 2.0, 0.08);
}

TEST(SkinModel, MovesWithARigidMotion) {
  const auto pts = aircraft(2.0, 0, 0, 20.0);
  const Eigen::Isometry3d T = Eigen::Translation3d(5, -3, 7) * Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized());
  std::vector<Eigen::Vector3d> moved;
  for (const auto& p : pts) moved.push_back(T * p);
  const CylFrame frame2(T * kFrame.origin(), T.linear() * kFrame.ez(), T.linear() * kFrame.ey());
  const SkinModel a = SkinModel::fit(pts, kFrame), b = SkinModel::fit(moved, frame2);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(2, 0, 3), Eigen::Vector3d(9, 0, 10), Eigen::Vector3d(0, 5, 12)})
    EXPECT_NEAR(a.distance(q), b.distance(T * q), 1e-3);
}

TEST(SkinModel, APlateIsNoClosedBody) {
  std::vector<Eigen::Vector3d> plate;
  for (double x = -5; x <= 5; x += 0.02)
    for (double z = 0; z <= 10; z += 0.05) plate.emplace_back(x, 0.0, z);
  EXPECT_FALSE(SkinModel::fit(plate, kFrame).fitted());
  EXPECT_FALSE(SkinModel::fit({}, kFrame).fitted());
}
