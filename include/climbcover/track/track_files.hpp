// What `climbcover track` writes into the plan folder (track output version 1):
//
// track.csv, one row per kept simulation step (every --every-th, and the last):
//   time_s,theta,axial,psi,x,y,z,qx,qy,qz,qw,waypoint
// time in seconds; theta (rad), axial (m) and psi (rad) the planar state of
// eq. (7) in grid.json's convention (theta within [theta_min, theta_min +
// 2 pi), psi 0 along +theta and pi/2 along +z); x, y, z (m) and the
// quaternion the robot's 3D pose in the mesh's coordinates (z axis the
// outward normal, x axis the heading, w >= 0); waypoint the target's index in
// the path (0 for path.csv's first data row). Six decimals, nine for the
// quaternion, LF line ends.
//
// track.json: completion, time, distance, deviation from the planned path,
// the share of free cells the sensor swept, the settings, and the places of
// largest deviation.
#pragma once
#include <string>

#include "climbcover/track/simulation.hpp"

namespace climbcover::track {

inline constexpr const char* kTrackCsvFile = "track.csv";
inline constexpr const char* kTrackJsonFile = "track.json";
inline constexpr const char* kTrackCsvHeader = "time_s,theta,axial,psi,x,y,z,qx,qy,qz,qw,waypoint";

std::string trackCsv(const TrackResult& result);
std::string trackJson(const TrackResult& result, const TrackSettings& settings);

}  // namespace climbcover::track
