// The simulated trajectory that `climbcover track` writes beside a plan
// (PLAN_DIR/track.csv), parsed from its text. Header, exactly:
//   time_s,theta,axial,psi,x,y,z,qx,qy,qz,qw,waypoint
// theta in radians and axial in metres in the grid's convention, one row per
// simulation step. What the figures draw, what `coverage` sweeps and what the
// ROS bag replays is kept.
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace climbcover::render {

inline constexpr const char* kTrackHeader = "time_s,theta,axial,psi,x,y,z,qx,qy,qz,qw,waypoint";

struct TrackSample {
  double time_s = 0, theta = 0, axial = 0;
  Eigen::Vector3d position{0, 0, 0};
  Eigen::Quaterniond orientation{1, 0, 0, 0};  // body to mesh: z the normal, x the heading (coverage)
  long waypoint = 0;                           // the target's index in path.csv's rows
};

struct Track {
  std::vector<TrackSample> samples;
};

// Throws InputError naming `source` (and the line) when the header differs,
// a row has the wrong number of fields or a field is not a finite number.
Track parseTrackCsv(const std::string& text, const std::string& source);

}  // namespace climbcover::render
