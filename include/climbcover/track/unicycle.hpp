// The paper's path-following controller (section 4.2): a unicycle on the
// unfolded surface, steered towards one waypoint at a time.
//   set-point   psi_s = atan2(z_w - z, rho_w theta_w - rho theta)
//   turn rate   omega = K (psi_s - psi), the error wrapped into (-pi, pi]
//   speed       v = speed when |psi_s - psi| < heading threshold, else 0
// so the robot turns in place towards the waypoint, then drives while it
// keeps correcting. The kinematics on the unfolded plane (arc length rho
// theta against z):  theta' = v cos(psi) / rho,  z' = v sin(psi),  psi' = omega.
#pragma once
#include <string>

#include "climbcover/track/planar_state.hpp"

namespace climbcover::track {

// ArcFormula (planar_state.hpp) for the set-point:
//   paper  atan2(z_w - z, rho_w theta_w - rho theta), as printed
//   arc    atan2(z_w - z, rho_m (theta_w - theta)), rho_m = (rho_w + rho) / 2: a true arc length

struct ControllerSettings {
  double speed = 0.1;              // m/s, forward speed when aligned (--speed)
  double gain = 2.0;               // 1/s, K (--gain)
  double heading_threshold = 0.1;  // rad, drive only below this heading error (--heading-threshold)
  ArcFormula formula = ArcFormula::arc;  // --formula; the simulation uses it for eq. (7) too
};

struct UnicycleCommand {
  double v = 0;      // m/s
  double omega = 0;  // rad/s
};

// Angle into (-pi, pi].
double wrapAngle(double a);

class WaypointController {
 public:
  // Throws InputError naming --speed, --gain or --heading-threshold when
  // not positive and finite (or the threshold not below pi).
  explicit WaypointController(const ControllerSettings& settings);

  const ControllerSettings& settings() const { return s_; }
  double setPoint(const PlanarState& robot, const WaypointTarget& w) const;
  UnicycleCommand command(const PlanarState& robot, const WaypointTarget& w) const;

 private:
  ControllerSettings s_;
};

// One explicit Euler step of the unicycle on the unfolded plane, at radius
// `rho` (R under the robot). Theta is not wrapped: a robot that crosses the
// seam leaves [theta_min, theta_min + 2 pi), which the simulation reports.
PlanarState integrate(const PlanarState& s, const UnicycleCommand& c, double dt, double rho);

}  // namespace climbcover::track
