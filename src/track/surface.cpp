#include "climbcover/track/surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace climbcover::track {

UnfoldedSurface::UnfoldedSurface(const GridAssets& assets, double lever, ArcFormula formula)
    : assets_(&assets), planar_(assets.frame, assets.geometry.theta_min, lever, formula) {}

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
  const GridGeometry& g = assets_->geometry;
  const CylFrame& f = planar_.frame();
  const Eigen::Vector3d radial = f.radial(theta);
  const Eigen::Vector3d e_theta = -std::sin(theta) * f.ex() + std::cos(theta) * f.ey();
  // R's slopes by central differences over half a cell (the bilinear
  // surface is smooth inside a cell; half a cell spans at most one kink).
  const double ht = 0.25 * g.dtheta, hz = 0.25 * g.dz;
  const double r = rho(theta, z);
  double r_theta = (rho(theta + ht, z) - rho(theta - ht, z)) / (2 * ht);
  double r_z = (rho(theta, z + hz) - rho(theta, z - hz)) / (2 * hz);
  if (!std::isfinite(r_theta)) r_theta = 0;
  if (!std::isfinite(r_z)) r_z = 0;
  const Eigen::Vector3d s_arc = e_theta + (r > 0 ? r_theta / r : 0.0) * radial;  // dS / (R dtheta)
  const Eigen::Vector3d s_z = f.ez() + r_z * radial;                            // dS / dz
  const Eigen::Vector3d t = std::cos(psi) * s_arc + std::sin(psi) * s_z;
  return t.norm() > 1e-12 ? t.normalized() : e_theta;
}

Pose UnfoldedSurface::pose(double theta, double z, double psi) const {
  Pose p;
  p.position = point(theta, z);
  const Eigen::Vector3d x = heading(theta, z, psi);
  const Eigen::Vector3d n = normal(theta, z);
  Eigen::Vector3d up = n - n.dot(x) * x;
  // A normal along the heading (a broken N) gives no up: take R's own normal.
  if (up.norm() < 1e-6) {
    const Eigen::Vector3d side = heading(theta, z, psi + M_PI / 2);
    up = side.cross(x);
    if (up.dot(planar_.frame().radial(theta)) < 0) up = -up;
  }
  const Eigen::Vector3d zz = up.normalized();
  Eigen::Matrix3d m;
  m.col(0) = x;
  m.col(1) = zz.cross(x);
  m.col(2) = zz;
  p.orientation = Eigen::Quaterniond(m).normalized();
  if (p.orientation.w() < 0) p.orientation.coeffs() = -p.orientation.coeffs();
  return p;
}

}  // namespace climbcover::track
