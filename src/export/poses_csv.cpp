#include "climbcover/export/poses_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>

#include "climbcover/export/number_format.hpp"
#include "climbcover/track/pose.hpp"

namespace climbcover::io {

std::string posesCsv(const GridAssets& assets, const Plan& plan) {
  const std::vector<track::Pose> poses = track::waypointPoses(assets, plan.waypoints);
  std::string out;
  out.reserve(64 + plan.waypoints.size() * 110);
  out += kPosesCsvHeader;
  out += '\n';
  // A line at a time in a local buffer, one append each (path_csv.cpp).
  char line[24 + 16 + 2 * 12 + 7 * (kFixedMaxChars + 1) + 1];
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const Waypoint& w = plan.waypoints[n];
    const track::Pose& p = poses[n];
    char* c = std::to_chars(line, line + 24, n).ptr;
    *c++ = ',';
    const std::string_view kind = name(w.kind);
    std::memcpy(c, kind.data(), std::min<std::size_t>(kind.size(), 16));
    c += std::min<std::size_t>(kind.size(), 16);
    for (const int v : {w.cell.i, w.cell.j}) {
      *c++ = ',';
      c = std::to_chars(c, c + 12, v).ptr;
    }
    for (double v : {p.position.x(), p.position.y(), p.position.z()}) {
      *c++ = ',';
      c = formatFixed(c, v, 6);
    }
    const Eigen::Quaterniond& q = p.orientation;
    for (double v : {q.x(), q.y(), q.z(), q.w()}) {
      *c++ = ',';
      c = formatFixed(c, v, 9);
    }
    *c++ = '\n';
    out.append(line, std::size_t(c - line));
  }
  return out;
}

}  // namespace climbcover::io
