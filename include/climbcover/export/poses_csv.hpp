// poses.csv (plan output version 1): the path as robot poses, one row per
// waypoint in travel order, ready to become a nav_msgs/Path:
//   waypoint,kind,i,j,x,y,z,qx,qy,qz,qw
// waypoint is the row's index in path.csv (0 for its first data row), kind
// and i, j as there; x, y, z the waypoint's 3D point in metres (mesh
// coordinates) and qx, qy, qz, qw the orientation (Hamilton, body to mesh,
// w >= 0): the robot's z axis is the outward normal, its x axis points to the
// next waypoint (projected onto the tangent plane), y = z x x. A corner's
// pose already faces the next leg (the robot turns in place there); the last
// waypoint keeps the heading it arrived with (track::waypointPoses).
// Six decimals for positions, nine for the quaternion, LF line ends.
#pragma once
#include <string>

#include "climbcover/plan/planner.hpp"

namespace climbcover::io {

inline constexpr const char* kPosesCsvFile = "poses.csv";
inline constexpr const char* kPosesCsvHeader = "waypoint,kind,i,j,x,y,z,qx,qy,qz,qw";

std::string posesCsv(const GridAssets& assets, const Plan& plan);

}  // namespace climbcover::io
