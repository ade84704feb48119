#include "climbcover/grid/axis_frame.hpp"

#include <gtest/gtest.h>

#include "../support/error_of.hpp"

#include <cmath>
#include <functional>
#include <string>

#include "climbcover/core/error.hpp"

using namespace climbcover;
using climbcover::test::errorOf;

namespace {

// A thin-walled cylinder along `axis` through `centre` (radius 2.82, length
// 10), labelled `body`, with an optional nose cone at the `nose_end` side
// (-1: low end along `axis`, +1: high end, 0: none).
LabelledCloud tube(const Eigen::Vector3d& centre, const Eigen::Vector3d& axis, int nose_end,
                   LabelId body = label::kFuselage) {
  const CylFrame f(centre, axis, axis.cwiseAbs().x() < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  LabelledCloud c;
  for (int k = 0; k < 60; ++k)
    for (int m = 0; m <= 50; ++m) {
      c.points.push_back(f.toCartesian(2.82, 2 * M_PI * k / 60, -5.0 + 0.2 * m).cast<float>());
      c.labels.push_back(body);
    }
  if (nose_end != 0)
    for (int k = 0; k < 60; ++k)
      for (int m = 1; m <= 10; ++m) {
        const double along = nose_end * (5.0 + 0.2 * m);
        c.points.push_back(f.toCartesian(2.82 * (1 - m / 11.0), 2 * M_PI * k / 60, along).cast<float>());
        c.labels.push_back(label::kNose);
      }
  return c;
}

}  // namespace

TEST(AxisSpec, ParsesNamesSignsAndVectors) {
  EXPECT_EQ(AxisSpec::parse("auto").choice, AxisChoice::kAuto);
  EXPECT_EQ(AxisSpec::parse("x").choice, AxisChoice::kPlusX);
  EXPECT_EQ(AxisSpec::parse("+X").choice, AxisChoice::kPlusX);
  EXPECT_EQ(AxisSpec::parse(" -y ").choice, AxisChoice::kMinusY);
  EXPECT_EQ(AxisSpec::parse("-y").vector, Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(AxisSpec::parse("+z").vector, Eigen::Vector3d(0, 0, 1));
  const AxisSpec v = AxisSpec::parse("1, 1,0");
  EXPECT_EQ(v.choice, AxisChoice::kVector);
  EXPECT_NEAR((v.vector - Eigen::Vector3d(1, 1, 0).normalized()).norm(), 0, 1e-15);
  for (const char* name : {"auto", "+x", "-x", "+y", "-y", "+z", "-z"}) EXPECT_EQ(AxisSpec::parse(name).name(), name);
  EXPECT_NEAR((AxisSpec::parse(v.name()).vector - v.vector).norm(), 0, 1e-15);
}

TEST(AxisSpec, RejectsNonsenseNamingTheOption) {
  for (const char* bad : {"", "w", "xx", "1,2", "1,2,3,4", "0,0,0", "1,nan,0", "1,2,z"}) {
    const std::string msg = errorOf([&] { AxisSpec::parse(bad); });
    EXPECT_NE(msg.find("--axis"), std::string::npos) << "'" << bad << "' gave '" << msg << "'";
  }
}

TEST(ChooseFrame, AutoAxisIsThePrincipalDirectionNoseToTail) {
  const Eigen::Vector3d centre(3, -1, 7), d = Eigen::Vector3d(1, 0.3, -0.2).normalized();
  // Nose at the high end of d: the axis must point the other way.
  CylFrame f = chooseFrame(tube(centre, d, +1), LabelTable::paper(), {});
  EXPECT_NEAR((f.ez() + d).norm(), 0, 1e-6);
  // Origin: the fuselage points' centroid, which is on the axis (the nose
  // is not counted).
  EXPECT_NEAR((f.origin() - centre).norm(), 0, 1e-5);
  f = chooseFrame(tube(centre, d, -1), LabelTable::paper(), {});
  EXPECT_NEAR((f.ez() - d).norm(), 0, 1e-6);
}

TEST(ChooseFrame, WithoutNoseTheLargestComponentIsPositive) {
  const Eigen::Vector3d d = Eigen::Vector3d(-0.2, 0.1, -1).normalized();
  const CylFrame f = chooseFrame(tube({0, 0, 0}, d, 0), LabelTable::paper(), {});
  EXPECT_NEAR((f.ez() + d).norm(), 0, 1e-6);
  EXPECT_GT(f.ez().z(), 0);
}

TEST(ChooseFrame, DefaultUpIsYUnlessTheAxisRunsAlongY) {
  CylFrame f = chooseFrame(tube({0, 0, 0}, {1, 0, 0}, -1), LabelTable::paper(), {});
  EXPECT_NEAR((f.ey() - Eigen::Vector3d::UnitY()).norm(), 0, 1e-6);
  // theta = +pi/2 is up.
  EXPECT_NEAR(f.toCylindrical({0, 5, 0}).theta, M_PI / 2, 1e-6);
  f = chooseFrame(tube({0, 0, 0}, {0, 1, 0}, -1), LabelTable::paper(), {});
  EXPECT_NEAR((f.ey() - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-6);
  // A given up is made orthogonal to the axis.
  FrameSettings s;
  s.axis = AxisSpec::parse("x");
  s.up = Eigen::Vector3d(1, 0, 1);
  f = chooseFrame(tube({0, 0, 0}, {1, 0, 0}, -1), LabelTable::paper(), s);
  EXPECT_NEAR((f.ey() - Eigen::Vector3d::UnitZ()).norm(), 0, 1e-12);
}

TEST(ChooseFrame, ExplicitAxisAndOriginAreKept) {
  FrameSettings s;
  s.axis = AxisSpec::parse("-x");
  s.origin = Eigen::Vector3d(1, 2, 3);
  // The nose would say +x: an explicit axis is the user's choice.
  const CylFrame f = chooseFrame(tube({0, 0, 0}, {1, 0, 0}, -1), LabelTable::paper(), s);
  EXPECT_EQ(f.ez(), Eigen::Vector3d(-1, 0, 0));
  EXPECT_EQ(f.origin(), Eigen::Vector3d(1, 2, 3));
  // With everything explicit no body points are needed.
  EXPECT_NO_THROW(chooseFrame(LabelledCloud{}, LabelTable::paper(), s));
}

TEST(ChooseFrame, UpParallelToTheAxisNamesUp) {
  FrameSettings s;
  s.axis = AxisSpec::parse("y");
  s.up = Eigen::Vector3d(0, -2, 0);
  const std::string msg = errorOf([&] { chooseFrame(tube({0, 0, 0}, {0, 1, 0}, 0), LabelTable::paper(), s); });
  EXPECT_NE(msg.find("--up"), std::string::npos) << msg;
}

TEST(ChooseFrame, FallsBackToTraversablePointsThenFails) {
  // Only windows (traversable): they stand for the body.
  const Eigen::Vector3d d = Eigen::Vector3d(0, 0.6, 0.8);
  LabelledCloud windows = tube({1, 1, 1}, d, 0, label::kWindow);
  EXPECT_TRUE(bodyLabels(windows, LabelTable::paper())[label::kWindow]);
  EXPECT_NEAR(std::abs(chooseFrame(windows, LabelTable::paper(), {}).ez().dot(d)), 1, 1e-6);

  // With fuselage points present, windows are not body points.
  LabelledCloud both = tube({0, 0, 0}, {1, 0, 0}, 0);
  both.points.push_back({100, 100, 100});
  both.labels.push_back(label::kWindow);
  const auto body = bodyLabels(both, LabelTable::paper());
  EXPECT_TRUE(body[label::kFuselage]);
  EXPECT_FALSE(body[label::kWindow]);

  // Wings and hatches only (nothing traversable, no fuselage).
  LabelledCloud none = tube({0, 0, 0}, {1, 0, 0}, 0, label::kWing);
  const std::string msg = errorOf([&] { chooseFrame(none, LabelTable::paper(), {}); });
  EXPECT_NE(msg.find("no fuselage-labelled points"), std::string::npos) << msg;
}
