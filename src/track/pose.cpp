#include "climbcover/track/pose.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace climbcover::track {
namespace {

// `v` with its component along unit `n` removed, or zero when too short to
// give a direction (1e-9 of its own length, or nothing at all).
Eigen::Vector3d tangentPart(const Eigen::Vector3d& v, const Eigen::Vector3d& n) {
  const Eigen::Vector3d t = v - v.dot(n) * n;
  const double len = v.norm();
  if (!(len > 0) || !(t.norm() > 1e-9 * len)) return Eigen::Vector3d::Zero();
  return t.normalized();
}

}  // namespace

Eigen::Quaterniond robotOrientation(const Eigen::Vector3d& normal, const Eigen::Vector3d& travel,
                                    const Eigen::Vector3d& fallback) {
  const Eigen::Vector3d z = normal.normalized();
  Eigen::Vector3d x = tangentPart(travel, z);
  if (x.isZero()) x = tangentPart(fallback, z);
  if (x.isZero()) x = tangentPart(Eigen::Vector3d::UnitX(), z);
  if (x.isZero()) x = tangentPart(Eigen::Vector3d::UnitY(), z);
  const Eigen::Vector3d y = z.cross(x);
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = y;
  m.col(2) = z;
  Eigen::Quaterniond q(m);
  q.normalize();
  // q and -q are the same rotation: pick w >= 0 so the file is deterministic.
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  return q;
}

Eigen::Vector3d waypointNormal(const GridAssets& assets, const Waypoint& w) {
  const Eigen::Vector3d n = w.normal;
  if (n.allFinite() && n.norm() > 0.5) return n.normalized();
  return assets.frame.radial(assets.geometry.theta(w.cell.i));
}

std::vector<Pose> waypointPoses(const GridAssets& assets, const std::vector<Waypoint>& waypoints) {
  std::vector<Pose> poses(waypoints.size());
  for (std::size_t n = 0; n < waypoints.size(); ++n) {
    const Waypoint& w = waypoints[n];
    Eigen::Vector3d travel = Eigen::Vector3d::Zero();
    if (n + 1 < waypoints.size())
      travel = waypoints[n + 1].position - w.position;
    else if (n > 0)
      travel = w.position - waypoints[n - 1].position;
    // +theta tangent at the cell: the direction of the inspection segments.
    const double t = assets.geometry.theta(w.cell.i);
    const Eigen::Vector3d plus_theta = -std::sin(t) * assets.frame.ex() + std::cos(t) * assets.frame.ey();
    poses[n].position = w.position;
    poses[n].orientation = robotOrientation(waypointNormal(assets, w), travel, plus_theta);
  }
  return poses;
}

}  // namespace climbcover::track
