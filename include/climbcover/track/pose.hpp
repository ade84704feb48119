// Robot poses on the fuselage in the usual robotics convention (issue 8):
// metres, and an orientation whose z axis is the outward surface normal, whose
// x axis is the direction of travel projected onto the tangent plane, and
// y = z x x (right-handed). This is what a nav_msgs/Path of PoseStamped
// carries, and what poses.csv writes per waypoint.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/waypoint.hpp"

namespace climbcover::track {

struct Pose {
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Quaterniond orientation{1, 0, 0, 0};  // body to mesh coordinates

  Eigen::Vector3d xAxis() const { return orientation * Eigen::Vector3d::UnitX(); }
  Eigen::Vector3d zAxis() const { return orientation * Eigen::Vector3d::UnitZ(); }
};

// The orientation with z along `normal` and x along `travel` projected onto
// the plane normal to it. When `travel` is (nearly) along the normal, or
// zero, x is `fallback` projected instead (callers pass the +theta tangent).
// Normalised and with w >= 0, so one rotation always gives the same four numbers.
Eigen::Quaterniond robotOrientation(const Eigen::Vector3d& normal, const Eigen::Vector3d& travel,
                                    const Eigen::Vector3d& fallback);

// The unit outward normal a waypoint carries, or the frame's radial direction
// at the cell when the grid has none there (a zero or non-finite N(i, j)).
Eigen::Vector3d waypointNormal(const GridAssets& assets, const Waypoint& w);

// One pose per waypoint, in travel order. Waypoint n faces waypoint n+1: the
// robot turns in place at n (the paper's controller aligns first, then
// drives), so a corner's pose already looks along the next leg. The last
// waypoint keeps the heading it arrived with (from n-1 to n); a path of one
// waypoint faces +theta.
std::vector<Pose> waypointPoses(const GridAssets& assets, const std::vector<Waypoint>& waypoints);

}  // namespace climbcover::track
