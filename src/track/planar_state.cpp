#include "climbcover/track/planar_state.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "climbcover/core/error.hpp"

namespace climbcover::track {

PlanarFrame::PlanarFrame(const CylFrame& frame, double theta_min, double lever, ArcFormula formula)
    : frame_(frame), theta_min_(theta_min), lever_(lever), formula_(formula) {
  if (!(lever > 0) || !std::isfinite(lever)) throw std::invalid_argument("planar state lever must be positive");
  if (!std::isfinite(theta_min)) throw std::invalid_argument("planar state theta_min must be finite");
}

double PlanarFrame::wrapTheta(double theta) const {
  double t = std::fmod(theta - theta_min_, 2 * M_PI);
  if (t < 0) t += 2 * M_PI;
  if (t >= 2 * M_PI) t = 0;  // fmod of a value a hair below 2 pi, plus rounding
  return theta_min_ + t;
}

double PlanarFrame::adjustAcrossSeam(double theta_1, double theta_2) {
  if (theta_2 - theta_1 > M_PI) return theta_2 - 2 * M_PI;
  if (theta_2 - theta_1 < -M_PI) return theta_2 + 2 * M_PI;
  return theta_2;
}

PlanarState PlanarFrame::state(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) const {
  const Eigen::Vector3d v = orientation.normalized() * Eigen::Vector3d::UnitX();
  const Cylindrical p1 = frame_.toCylindrical(position);
  const Cylindrical p2 = frame_.toCylindrical(position + lever_ * v);
  const double theta_1 = wrapTheta(p1.theta);
  const double theta_2 = adjustAcrossSeam(theta_1, wrapTheta(p2.theta));
  PlanarState s;
  s.theta = theta_1;
  s.z = p1.axial;
  const double arc =
      formula_ == ArcFormula::paper ? p2.rho * theta_2 - p1.rho * theta_1 : p1.rho * (theta_2 - theta_1);
  s.psi = std::atan2(p2.axial - p1.axial, arc);
  s.rho = p1.rho;
  return s;
}

WaypointTarget waypointTarget(const GridAssets& assets, CellIndex c) {
  const GridGeometry& g = assets.geometry;
  const std::string where = "cell (" + std::to_string(c.i) + ", " + std::to_string(c.j) + ")";
  if (!g.inside(c.i, c.j)) throw InputError(where, "is outside the grid");
  const double rho = assets.radius[g.index(c)];
  if (!std::isfinite(rho)) throw InputError(where, "has no surface (R is NaN), so it cannot be a waypoint");
  return {g.theta(c.i), g.axial(c.j), rho};
}

}  // namespace climbcover::track
