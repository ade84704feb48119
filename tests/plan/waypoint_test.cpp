#include "climbcover/plan/waypoint.hpp"

#include <gtest/gtest.h>

#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(WaypointKind, NamesRoundTrip) {
  for (WaypointKind k : {WaypointKind::inspect, WaypointKind::connect}) EXPECT_EQ(parseWaypointKind(name(k)), k);
  EXPECT_EQ(name(WaypointKind::inspect), "inspect");
  EXPECT_EQ(name(WaypointKind::connect), "connect");
  EXPECT_FALSE(parseWaypointKind("Inspect").has_value());
  EXPECT_FALSE(parseWaypointKind("").has_value());
}

TEST(Waypoint, UsesTheInverseTransform) {
  GridAssets a = cylinder(40, 10, 2.5);
  a.frame = CylFrame({1, 2, 3}, {0, 0, 1}, {0, 1, 0});
  const Waypoint w = makeWaypoint(a, {30, 4}, WaypointKind::connect, 7);
  EXPECT_EQ(w.cell, (CellIndex{30, 4}));
  EXPECT_EQ(w.kind, WaypointKind::connect);
  EXPECT_EQ(w.segment, 7);
  const Cylindrical c = a.frame.toCylindrical(w.position);
  EXPECT_NEAR(c.rho, 2.5, 1e-6);
  EXPECT_NEAR(c.theta, a.geometry.theta(30), 1e-9);
  EXPECT_NEAR(c.axial, a.geometry.axial(4), 1e-9);
  EXPECT_NEAR((w.normal - a.normalAt(30, 4)).norm(), 0, 1e-12);
  EXPECT_NEAR(w.normal.norm(), 1, 1e-6);
}
