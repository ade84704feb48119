// The barrel axis fit (axis_fit.hpp) against bodies whose true axis is known:
// an upswept tail cone and a belly fairing tilt the principal direction, the
// fit must not be tilted.
#include "climbcover/grid/axis_fit.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <random>

#include "climbcover/grid/axis_frame.hpp"

using namespace climbcover;

namespace {

constexpr double kR = 2.82;

// Fuselage-labelled body along +x of `f` (barrel x in [0, 30] of radius kR
// about the axis; tail cone x in [30, 44] shrinking to 0.4 m with its centre
// rising 1.9 m, as the bundled example's; optionally a belly fairing bulging
// 0.4 m under x in [10, 20]) and a nose-labelled cone ahead of x = 0.
LabelledCloud aircraft(const CylFrame& f, bool fairing) {
  LabelledCloud c;
  auto add = [&](double rho, double theta, double x, double lift, LabelId l) {
    c.points.push_back((f.toCartesian(rho, theta, x) + lift * f.ey()).cast<float>());
    c.labels.push_back(l);
  };
  const int around = 90;
  for (int m = 0; m <= 440; ++m) {
    const double x = 0.1 * m;
    const double s = std::max(0.0, (x - 30) / 14);
    const double rho = x <= 30 ? kR : kR + (0.4 - kR) * s, lift = 1.9 * std::pow(s, 1.5);
    for (int k = 0; k < around; ++k) {
      const double theta = 2 * M_PI * (k + 0.5 * (m % 2)) / around;
      double r = rho;
      // The fairing: a bump on the belly, theta within 40 degrees of -pi/2.
      const double from_belly = std::abs(std::remainder(theta + M_PI / 2, 2 * M_PI));
      if (fairing && x >= 10 && x <= 20 && from_belly < 0.7)
        r += 0.4 * std::cos(from_belly / 0.7 * M_PI / 2) * std::sin((x - 10) / 10 * M_PI);
      add(r, theta, x, lift, label::kFuselage);
    }
  }
  for (int m = 1; m <= 30; ++m)
    for (int k = 0; k < around; ++k) add(kR * (1 - m / 31.0), 2 * M_PI * k / around, -0.1 * m, 0, label::kNose);
  return c;
}

double angleDeg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0)) * 180 / M_PI;
}

// Distance from p to the line through o along d.
double lineDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector3d v = p - o;
  return (v - v.dot(d.normalized()) * d.normalized()).norm();
}

Eigen::Vector3d principalAxis(const LabelledCloud& c) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.labels[k] == label::kFuselage) mean += c.points[k].cast<double>(), ++n;
  mean /= n;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.labels[k] == label::kFuselage) {
      const Eigen::Vector3d d = c.points[k].cast<double>() - mean;
      cov += d * d.transpose();
    }
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(cov).eigenvectors().col(2);
}

std::vector<Eigen::Vector2d> circle(const Eigen::Vector2d& c, double r, int n, double from = 0, double span = 2 * M_PI) {
  std::vector<Eigen::Vector2d> p;
  for (int k = 0; k < n; ++k) {
    const double a = from + span * k / n;
    p.push_back(c + r * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  return p;
}

}  // namespace

TEST(FitCircle, FindsTheCircleUnderOutliersAndRefusesArcsAndSquares) {
  const Eigen::Vector2d c(105.25, -40.5);  // far from the origin, as an aircraft in its model's coordinates
  CircleFit f = fitCircle(circle(c, kR, 120));
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR((f.centre - c).norm(), 0, 1e-9);
  EXPECT_NEAR(f.radius, kR, 1e-9);
  EXPECT_EQ(f.sectors, 16);

  // A fairing: a bulge up to 0.5 m outside the circle over 100 degrees,
  // sampled as densely as the circle (as a densified mesh is), on top of the
  // complete circle: trimmed away.
  std::vector<Eigen::Vector2d> bulged = circle(c, kR, 120);
  for (int k = 1; k < 34; ++k) {
    const double a = -2.4 + k * M_PI / 60, lift = 0.5 * std::sin(k * M_PI / 34);
    bulged.push_back(c + (kR + lift) * Eigen::Vector2d(std::cos(a), std::sin(a)));
  }
  const CircleFit plain = fitCircle(bulged);
  ASSERT_TRUE(plain.ok);
  EXPECT_NEAR((plain.centre - c).norm(), 0, 1e-6);
  EXPECT_NEAR(plain.radius, kR, 1e-6);
  EXPECT_GE(plain.inliers, 120u);  // the circle, and bulge points within 3 mm of it
  EXPECT_LE(plain.inliers, 122u);

  // A quarter circle is no cross-section; nor is a square.
  EXPECT_FALSE(fitCircle(circle(c, kR, 120, 0, M_PI / 2)).ok);
  std::vector<Eigen::Vector2d> square;
  for (int k = 0; k < 40; ++k) {
    const double s = -1 + 2.0 * k / 40;
    for (const Eigen::Vector2d& p : {Eigen::Vector2d(s, -1), Eigen::Vector2d(1, s), Eigen::Vector2d(-s, 1),
                                     Eigen::Vector2d(-1, -s)})
      square.push_back(c + kR * p);
  }
  EXPECT_FALSE(fitCircle(square).ok);
  EXPECT_FALSE(fitCircle(circle(c, kR, 10)).ok);  // too few points
}

TEST(FitBarrelAxis, TheUpsweptTailAndTheFairingDoNotTiltTheAxis) {
  const Eigen::Vector3d d = Eigen::Vector3d(1, 0.2, -0.1).normalized(), o(12, -3, 7);
  const CylFrame truth(o, d, Eigen::Vector3d::UnitY());
  const LabelledCloud c = aircraft(truth, true);
  // The oracle is meaningful: the principal direction is tilted by the tail.
  const double pca_tilt = angleDeg(principalAxis(c).cwiseAbs(), d.cwiseAbs());
  EXPECT_GT(std::min(pca_tilt, 180 - pca_tilt), 0.5);

  const CylFrame f = chooseFrame(c, LabelTable::paper(), {});
  EXPECT_LT(angleDeg(f.ez(), d), 0.005);  // nose to tail, and on the barrel's axis
  EXPECT_LT(lineDistance(f.origin(), o, d), 1e-3);
  // The origin's axial position is the fuselage points' centroid's.
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  int n = 0;
  for (std::size_t k = 0; k < c.size(); ++k)
    if (c.labels[k] == label::kFuselage) centroid += c.points[k].cast<double>(), ++n;
  centroid /= n;
  EXPECT_NEAR(d.dot(f.origin() - centroid), 0, 1e-3);
  // ... which is off the axis: the origin was really moved.
  EXPECT_GT(lineDistance(centroid, o, d), 0.05);
}

TEST(FitBarrelAxis, MovesRigidlyWithTheCloud) {
  const CylFrame truth({0, 0, 0}, {1, 0, 0}, {0, 1, 0});
  const LabelledCloud a = aircraft(truth, true);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  const Eigen::Matrix3d q = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized())
                                .toRotationMatrix();
  const Eigen::Vector3d t(-31.5, 8.25, 120.0);
  LabelledCloud b = a;
  for (auto& p : b.points) p = (q * p.cast<double>() + t).cast<float>();
  const CylFrame fa = chooseFrame(a, LabelTable::paper(), {});
  FrameSettings moved;
  moved.up = q * Eigen::Vector3d::UnitY();
  const CylFrame fb = chooseFrame(b, LabelTable::paper(), moved);
  EXPECT_LT(angleDeg(fb.ez(), q * fa.ez()), 1e-4);
  EXPECT_LT((fb.origin() - (q * fa.origin() + t)).norm(), 1e-4);
}

TEST(FitBarrelAxis, AnExplicitDirectionGetsTheBarrelsCentreLineAsOrigin) {
  const Eigen::Vector3d o(0, 0.3, 0);
  const CylFrame truth(o, {1, 0, 0}, {0, 1, 0});
  const LabelledCloud c = aircraft(truth, true);
  FrameSettings s;
  s.axis = AxisSpec::parse("x");
  const CylFrame f = chooseFrame(c, LabelTable::paper(), s);
  EXPECT_EQ(f.ez(), Eigen::Vector3d::UnitX());
  EXPECT_LT(std::hypot(f.origin().y() - o.y(), f.origin().z() - o.z()), 1e-3);

  // With the origin given too, nothing is fitted.
  s.origin = Eigen::Vector3d(1, 2, 3);
  EXPECT_EQ(chooseFrame(c, LabelTable::paper(), s).origin(), Eigen::Vector3d(1, 2, 3));
}

TEST(FitBarrelAxis, WithoutACircularSectionThePrincipalAxisAndCentroidStay) {
  // A flat box body: no slice is a circle.
  LabelledCloud c;
  for (int i = 0; i <= 100; ++i)
    for (int k = 0; k < 40; ++k) {
      const double s = -1 + 2.0 * k / 40, x = 0.1 * i;
      for (const Eigen::Vector2d& p : {Eigen::Vector2d(s, -1), Eigen::Vector2d(1, s), Eigen::Vector2d(-s, 1),
                                       Eigen::Vector2d(-1, -s)}) {
        c.points.emplace_back(float(x), float(0.5 * p.x() + 0.2), float(0.25 * p.y() - 0.1));
        c.labels.push_back(label::kFuselage);
      }
    }
  std::vector<Eigen::Vector3d> pts;
  for (const auto& p : c.points) pts.push_back(p.cast<double>());
  const AxisFit fit = fitBarrelAxis(pts, {5, 0.2, -0.1}, {1, 0, 0}, true);
  EXPECT_FALSE(fit.ok);
  const CylFrame f = chooseFrame(c, LabelTable::paper(), {});
  EXPECT_LT(angleDeg(f.ez().cwiseAbs(), Eigen::Vector3d::UnitX()), 1e-6);
  EXPECT_LT((f.origin() - Eigen::Vector3d(5, 0.2, -0.1)).norm(), 1e-4);
}
