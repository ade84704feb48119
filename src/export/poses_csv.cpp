#include "climbcover/export/poses_csv.hpp"

#include "climbcover/export/number_format.hpp"
#include "climbcover/track/pose.hpp"

namespace climbcover::io {

std::string posesCsv(const GridAssets& assets, const Plan& plan) {
  const std::vector<track::Pose> poses = track::waypointPoses(assets, plan.waypoints);
  std::string out;
  out.reserve(64 + plan.waypoints.size() * 110);
  out += kPosesCsvHeader;
  out += '\n';
  for (std::size_t n = 0; n < poses.size(); ++n) {
    const Waypoint& w = plan.waypoints[n];
    const track::Pose& p = poses[n];
    out += std::to_string(n);
    out += ',';
    out += name(w.kind);
    out += ',';
    out += std::to_string(w.cell.i);
    out += ',';
    out += std::to_string(w.cell.j);
    for (double v : {p.position.x(), p.position.y(), p.position.z()}) {
      out += ',';
      appendFixed(out, v, 6);
    }
    const Eigen::Quaterniond& q = p.orientation;
    for (double v : {q.x(), q.y(), q.z(), q.w()}) {
      out += ',';
      appendFixed(out, v, 9);
    }
    out += '\n';
  }
  return out;
}

}  // namespace climbcover::io
