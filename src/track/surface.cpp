#include "climbcover/track/surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace climbcover::track {

UnfoldedSurface::UnfoldedSurface(const GridAssets& assets, double lever)
    : assets_(&assets), planar_(assets.frame, assets.geometry.theta_min, lever) {}

UnfoldedSurface::Corners UnfoldedSurface::corners(double theta, double z) const {
  const GridGeometry& g = assets_->geometry;
  // Continuous cell coordinates: cell centres sit at integers.
  const double u = (theta - g.theta_min) / g.dtheta - 0.5;
  const double v = std::clamp((z - g.z_min) / g.dz - 0.5, 0.0, double(g.j_max - 1));
  const double fu = std::floor(u), fv = std::min(std::floor(v), double(std::max(0, g.j_max - 2)));
  const double a = u - fu, b = v - fv;
  Corners c;
  c.i[0] = g.wrapRow(int(fu));
  c.i[1] = g.wrapRow(int(fu) + 1);
  c.j[0] = int(fv);
  c.j[1] = std::min(int(fv) + 1, g.j_max - 1);
  c.w[0][0] = (1 - a) * (1 - b);
  c.w[1][0] = a * (1 - b);
  c.w[0][1] = (1 - a) * b;
  c.w[1][1] = a * b;
  return c;
}

double UnfoldedSurface::rho(double theta, double z) const {
  const Corners c = corners(theta, z);
  double sum = 0, weight = 0, nearest = std::numeric_limits<double>::quiet_NaN(), best = -1;
  for (int p = 0; p < 2; ++p)
    for (int q = 0; q < 2; ++q) {
      const double r = assets_->radius[assets_->geometry.index(c.i[p], c.j[q])];
      if (!std::isfinite(r)) continue;
      sum += c.w[p][q] * r;
      weight += c.w[p][q];
      if (c.w[p][q] > best) best = c.w[p][q], nearest = r;
    }
  // A point exactly on a corner with surface gets weight 1 there; one whose
  // surfaced corners all have weight 0 takes the nearest surfaced corner.
  return weight > 1e-12 ? sum / weight : nearest;
}

Eigen::Vector3d UnfoldedSurface::normal(double theta, double z) const {
  const Corners c = corners(theta, z);
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (int p = 0; p < 2; ++p)
    for (int q = 0; q < 2; ++q) {
      const std::size_t k = assets_->geometry.index(c.i[p], c.j[q]);
      const Eigen::Vector3d n(assets_->normal[3 * k], assets_->normal[3 * k + 1], assets_->normal[3 * k + 2]);
      if (n.allFinite() && n.norm() > 0.5 && std::isfinite(assets_->radius[k])) sum += c.w[p][q] * n.normalized();
    }
  if (sum.norm() > 1e-6) return sum.normalized();
  return planar_.frame().radial(theta);
}

Eigen::Vector3d UnfoldedSurface::point(double theta, double z) const {
  return planar_.frame().toCartesian(rho(theta, z), theta, z);
}

Eigen::Vector3d UnfoldedSurface::heading(double theta, double z, double psi) const {
  const CylFrame& f = planar_.frame();
  const Eigen::Vector3d e_theta = -std::sin(theta) * f.ex() + std::cos(theta) * f.ey();
  const Eigen::Vector3d t = std::cos(psi) * e_theta + std::sin(psi) * f.ez();
  const Eigen::Vector3d n = normal(theta, z);
  const Eigen::Vector3d tangent = t - t.dot(n) * n;
  return tangent.norm() > 1e-9 ? tangent.normalized() : t;
}

Pose UnfoldedSurface::pose(double theta, double z, double psi) const {
  Pose p;
  p.position = point(theta, z);
  const Eigen::Vector3d n = normal(theta, z);
  const CylFrame& f = planar_.frame();
  const Eigen::Vector3d e_theta = -std::sin(theta) * f.ex() + std::cos(theta) * f.ey();
  p.orientation = robotOrientation(n, heading(theta, z, psi), e_theta);
  return p;
}

}  // namespace climbcover::track
