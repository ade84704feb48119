// Robot poses at the waypoints: the robotics convention poses.csv promises.
#include "climbcover/track/pose.hpp"

#include <gtest/gtest.h>

#include "export_fixture.hpp"

using namespace climbcover;
using namespace climbcover::testing;

TEST(WaypointPoses, FollowTheConventionAlongARealPlan) {
  const GridAssets a = exportAssets();  // off-origin frame, obstacles, a seam-crossing wing
  const Plan p = exportPlan(a);
  const auto poses = track::waypointPoses(a, p.waypoints);
  ASSERT_EQ(poses.size(), p.waypoints.size());
  ASSERT_GT(poses.size(), 100u);
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const track::Pose& q = poses[n];
    const Eigen::Matrix3d m = q.orientation.toRotationMatrix();
    const Eigen::Vector3d x = m.col(0), y = m.col(1), z = m.col(2);
    EXPECT_NEAR(q.orientation.norm(), 1.0, 1e-12) << n;
    EXPECT_GE(q.orientation.w(), 0.0) << n;
    EXPECT_EQ(q.position, p.waypoints[n].position) << n;
    EXPECT_GT(z.dot(p.waypoints[n].normal.normalized()), 1 - 1e-9) << n;
    EXPECT_NEAR(x.dot(z), 0.0, 1e-12) << n;
    EXPECT_LT((y - z.cross(x)).norm(), 1e-12) << "right-handed, y = z x x, at " << n;
    // x points to the next waypoint: the step lies in the x-z plane, ahead.
    const Eigen::Vector3d step = n + 1 < poses.size() ? p.waypoints[n + 1].position - p.waypoints[n].position
                                                      : p.waypoints[n].position - p.waypoints[n - 1].position;
    EXPECT_GT(x.dot(step), 0.5 * step.norm()) << n;
    EXPECT_NEAR(y.dot(step), 0.0, 1e-9 * step.norm()) << n;
  }
}

TEST(WaypointPoses, LastWaypointKeepsItsArrivalHeadingAndOneWaypointFacesPlusTheta) {
  const GridAssets a = cylinder(24, 10, 2.0);
  std::vector<Waypoint> w = {makeWaypoint(a, {3, 4}, WaypointKind::inspect, 0),
                             makeWaypoint(a, {3, 5}, WaypointKind::inspect, 0)};
  const auto poses = track::waypointPoses(a, w);
  // Both face +z: the first towards the second, the last as it arrived.
  EXPECT_GT(poses[0].xAxis().z(), 1 - 1e-9);
  EXPECT_GT(poses[1].xAxis().z(), 1 - 1e-9);
  const auto single = track::waypointPoses(a, {w[0]});
  const double t = a.geometry.theta(3);
  const Eigen::Vector3d plus_theta(-std::sin(t), std::cos(t), 0);
  EXPECT_GT(single[0].xAxis().dot(plus_theta), 1 - 1e-9);
}

TEST(RobotOrientation, TravelAlongTheNormalFallsBack) {
  const Eigen::Vector3d n(0, 0, 1), fallback(0, 1, 0);
  const Eigen::Quaterniond q = track::robotOrientation(n, {0, 0, 5}, fallback);
  EXPECT_LT((q * Eigen::Vector3d::UnitX() - fallback).norm(), 1e-12);
  EXPECT_LT((q * Eigen::Vector3d::UnitZ() - n).norm(), 1e-12);
  // A tilted travel direction is projected, not rejected.
  const Eigen::Quaterniond r = track::robotOrientation(n, {1, 0, 1}, fallback);
  EXPECT_LT((r * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX()).norm(), 1e-12);
}

TEST(WaypointNormal, MissingNormalBecomesTheRadialDirection) {
  GridAssets a = cylinder(24, 10, 2.0);
  const std::size_t k = a.geometry.index(5, 5);
  a.normal[3 * k] = a.normal[3 * k + 1] = a.normal[3 * k + 2] = 0;
  const Waypoint w = makeWaypoint(a, {5, 5}, WaypointKind::inspect, 0);
  EXPECT_LT((track::waypointNormal(a, w) - a.frame.radial(a.geometry.theta(5))).norm(), 1e-12);
}
