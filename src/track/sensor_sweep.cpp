#include "climbcover/track/sensor_sweep.hpp"

#include <algorithm>
#include <cmath>

#include "climbcover/core/error.hpp"
#include "climbcover/track/unicycle.hpp"

namespace climbcover::track {

SensorSweep::SensorSweep(const GridGeometry& geometry, double width, double rho_ref, double resolution)
    : g_(geometry), width_(width), resolution_(resolution), swept_(geometry.cells(), 0) {
  if (!(width > 0) || !std::isfinite(width)) throw InputError("--sensor-width", "must be a positive width in metres");
  if (!(resolution_ > 0)) {
    const double arc = rho_ref > 0 && std::isfinite(rho_ref) ? rho_ref * g_.dtheta : g_.dz;
    resolution_ = std::min(g_.dz, arc) / 8;
  }
}

void SensorSweep::place(const PlanarState& s) {
  const double half = width_ / 2, tol = resolution_ / 2;
  const double rho = s.rho > 0 ? s.rho : 1.0;
  const double c = std::cos(s.psi), sn = std::sin(s.psi);
  // Line direction (-sin psi, cos psi) in (arc, z); the box around it.
  const double reach_s = half * std::abs(sn) + tol, reach_z = half * std::abs(c) + tol;
  const double u = (s.theta - g_.theta_min) / g_.dtheta - 0.5, du = reach_s / rho / g_.dtheta;
  const double v = (s.z - g_.z_min) / g_.dz - 0.5, dv = reach_z / g_.dz;
  const int j0 = std::max(0, int(std::ceil(v - dv))), j1 = std::min(g_.j_max - 1, int(std::floor(v + dv)));
  // Rows as unwrapped integers near u, so each centre's theta is the copy
  // nearest the robot and a line lying across the seam marks both sides.
  for (int i = int(std::ceil(u - du)); i <= int(std::floor(u + du)); ++i) {
    const double ds = rho * (g_.theta_min + (i + 0.5) * g_.dtheta - s.theta);
    const int row = g_.wrapRow(i);
    for (int j = j0; j <= j1; ++j) {
      const double dz = g_.axial(j) - s.z;
      const double along = -ds * sn + dz * c, across = ds * c + dz * sn;
      if (std::abs(along) <= half && std::abs(across) <= tol) swept_[g_.index(row, j)] = 1;
    }
  }
}

void SensorSweep::move(const PlanarState& a, const PlanarState& b) {
  const double rho = a.rho > 0 ? a.rho : 1.0;
  const double dpsi = wrapAngle(b.psi - a.psi);
  // Farthest travel of a line point: the centre's plus the ends' rotation.
  const double travel = std::hypot(rho * (b.theta - a.theta), b.z - a.z) + std::abs(dpsi) * width_ / 2;
  const int n = std::max(1, int(std::ceil(travel / resolution_)));
  for (int k = 1; k <= n; ++k) {
    const double f = double(k) / n;
    PlanarState s = a;
    s.theta = a.theta + f * (b.theta - a.theta);
    s.z = a.z + f * (b.z - a.z);
    s.psi = a.psi + f * dpsi;
    s.rho = a.rho + f * (b.rho - a.rho);
    place(s);
  }
}

std::size_t SensorSweep::countSwept(const std::vector<std::uint8_t>& mask) const {
  std::size_t n = 0;
  for (std::size_t k = 0; k < swept_.size() && k < mask.size(); ++k) n += mask[k] && swept_[k];
  return n;
}

}  // namespace climbcover::track
