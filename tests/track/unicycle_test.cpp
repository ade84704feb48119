// The controller law and the unfolded kinematics, step by step.
#include "climbcover/track/unicycle.hpp"

#include <gtest/gtest.h>

#include "../support/error_of.hpp"

using namespace climbcover;
using namespace climbcover::track;

TEST(WrapAngle, IntoMinusPiPi) {
  EXPECT_DOUBLE_EQ(wrapAngle(0.5), 0.5);
  EXPECT_NEAR(wrapAngle(2 * M_PI + 0.5), 0.5, 1e-12);
  EXPECT_NEAR(wrapAngle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrapAngle(3 * M_PI), M_PI, 1e-12);
}

TEST(WaypointController, TurnsInPlaceThenDrives) {
  ControllerSettings s;
  s.gain = 2;
  s.heading_threshold = 0.1;
  s.speed = 0.1;
  const WaypointController c(s);
  PlanarState r{0.0, 0.0, 0.0, 2.0};
  const WaypointTarget ahead{0.1, 0.0, 2.0}, left{0.0, 1.0, 2.0};
  UnicycleCommand cmd = c.command(r, ahead);
  EXPECT_DOUBLE_EQ(cmd.v, 0.1);
  EXPECT_NEAR(cmd.omega, 0.0, 1e-12);
  cmd = c.command(r, left);  // 90 degrees off: stop and turn towards +z
  EXPECT_EQ(cmd.v, 0.0);
  EXPECT_NEAR(cmd.omega, 2 * M_PI / 2, 1e-12);
  // Behind: the shorter way round, never more than pi.
  r.psi = 0.05;
  cmd = c.command(r, {-0.1, 0.0, 2.0});
  EXPECT_LE(std::abs(cmd.omega), 2 * M_PI);
  EXPECT_EQ(cmd.v, 0.0);
}

TEST(WaypointController, PaperSetPointCarriesTheRadiusDifferenceTimesTheta) {
  ControllerSettings s;
  s.formula = ArcFormula::paper;
  const WaypointController paper(s);
  s.formula = ArcFormula::arc;
  const WaypointController arc(s);
  // Same radius: the same angle either way.
  const PlanarState r{3.0, 1.0, 0.0, 2.0};
  const WaypointTarget same{3.0, 1.24, 2.0}, wider{3.0, 1.24, 2.1};
  EXPECT_NEAR(paper.setPoint(r, same), M_PI / 2, 1e-12);
  EXPECT_NEAR(arc.setPoint(r, same), M_PI / 2, 1e-12);
  // A waypoint straight ahead in +z but 10 cm wider: the paper's formula sees
  // 0.1 * 3 = 0.3 m of arc that is not there.
  EXPECT_NEAR(paper.setPoint(r, wider), std::atan2(0.24, 0.3), 1e-12);
  EXPECT_NEAR(arc.setPoint(r, wider), M_PI / 2, 1e-12);
}

TEST(WaypointController, RefusesBadSettingsNamingTheOption) {
  ControllerSettings s;
  s.speed = 0;
  EXPECT_NE(test::errorOf([&] { WaypointController{s}; }).find("--speed"), std::string::npos);
  s = {};
  s.gain = -1;
  EXPECT_NE(test::errorOf([&] { WaypointController{s}; }).find("--gain"), std::string::npos);
  s = {};
  s.heading_threshold = 4;
  EXPECT_NE(test::errorOf([&] { WaypointController{s}; }).find("--heading-threshold"), std::string::npos);
}

TEST(Integrate, ArcLengthAgainstZ) {
  const PlanarState s{0.5, 1.0, M_PI / 3, 2.0};
  const PlanarState n = integrate(s, {0.1, 0.2}, 0.5, 2.0);
  EXPECT_NEAR(n.theta, 0.5 + 0.1 * 0.5 * std::cos(M_PI / 3) / 2.0, 1e-15);
  EXPECT_NEAR(n.z, 1.0 + 0.1 * 0.5 * std::sin(M_PI / 3), 1e-15);
  EXPECT_NEAR(n.psi, M_PI / 3 + 0.1, 1e-15);
}
