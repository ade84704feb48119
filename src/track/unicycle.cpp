#include "climbcover/track/unicycle.hpp"

#include <cmath>

#include "climbcover/core/error.hpp"

namespace climbcover::track {

double wrapAngle(double a) {
  a = std::remainder(a, 2 * M_PI);  // [-pi, pi]
  return a <= -M_PI ? a + 2 * M_PI : a;
}

WaypointController::WaypointController(const ControllerSettings& settings) : s_(settings) {
  auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  if (!positive(s_.speed)) throw InputError("--speed", "must be a positive speed in m/s");
  if (!positive(s_.gain)) throw InputError("--gain", "must be a positive gain in 1/s");
  if (!positive(s_.heading_threshold) || !(s_.heading_threshold < M_PI))
    throw InputError("--heading-threshold", "must be an angle in radians between 0 and pi");
}

double WaypointController::setPoint(const PlanarState& r, const WaypointTarget& w) const {
  if (s_.formula == ArcFormula::paper) return std::atan2(w.z - r.z, w.rho * w.theta - r.rho * r.theta);
  return std::atan2(w.z - r.z, 0.5 * (w.rho + r.rho) * (w.theta - r.theta));
}

UnicycleCommand WaypointController::command(const PlanarState& r, const WaypointTarget& w) const {
  const double error = wrapAngle(setPoint(r, w) - r.psi);
  UnicycleCommand c;
  c.omega = s_.gain * error;
  c.v = std::abs(error) < s_.heading_threshold ? s_.speed : 0.0;
  return c;
}

PlanarState integrate(const PlanarState& s, const UnicycleCommand& c, double dt, double rho) {
  PlanarState n = s;
  n.theta += c.v * std::cos(s.psi) * dt / rho;
  n.z += c.v * std::sin(s.psi) * dt;
  n.psi = wrapAngle(s.psi + c.omega * dt);
  n.rho = rho;
  return n;
}

}  // namespace climbcover::track
