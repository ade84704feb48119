// The robot's planar state on the unfolded surface (paper section 4.2, eq. 7).
//
// A robot knows its 3D pose (odometry: position and quaternion). To follow
// the path it needs the state (theta, z, psi) in the unfolded plane, where
// distances are arc length rho * theta against the axial z:
//   v  = the robot's x axis (the quaternion applied to (1, 0, 0)),
//   P1 = the robot's position, P2 = P1 + lever * v,
//   (rho_k, theta_k, z_k) = the cylindrical coordinates of P_k in the
//   assets' frame (eq. 1, CylFrame),
//   theta = theta_1,  z = z_1,
//   psi   = atan2(z_2 - z_1, rho_2 theta_2 - rho_1 theta_1)            (eq. 7)
// with theta_2 moved by 2 pi when P1 and P2 straddle the seam, so that
// |theta_2 - theta_1| <= pi (for the paper's seam at +-pi, theta_2 then lies
// within [-2 pi, 2 pi] as the paper says).
//
// Seam: the paper puts it at theta = +-pi; a grid may put it anywhere
// (grid.json's theta_min, prepare --seam-deg). theta_1 is therefore given in
// the grid's range [theta_min, theta_min + 2 pi), which is the paper's
// [-pi, pi) for the default theta_min = -pi.
//
// The lever: the paper uses the unit vector (1 m). But rho_2 theta_2 -
// rho_1 theta_1 is an arc length only when rho_2 = rho_1; otherwise it holds
// an extra (rho_2 - rho_1) theta_1, which grows with theta_1 and can turn a
// 2 m fuselage's 45 degree heading into 33 or 63 degrees with a 1 m lever.
// On a cylinder, rho_2 - rho_1 = lever^2 / (2 rho) for travel along theta, so a
// short lever (1 cm by default) makes that error negligible there; on a
// tapered part (nose, tail cone) the error stays first order (slope * theta_1)
// whatever the lever. The tracking simulation shows it: on the demo the
// robot locks into a limit cycle at a wing-root fillet (docs/tracking.md).
// ArcFormula::arc therefore offers the same construction with one radius,
//   psi = atan2(z_2 - z_1, rho_1 (theta_2 - theta_1)),
// the angle of the robot's x axis in the cylinder's (e_theta, e_z) plane,
// which the radial part of the x axis cannot disturb.
//
// Waypoints (paper: (theta_w, z_w, rho_w) = (i dtheta, j dz, R(i, j))) use the
// grid's cell centres, grid.json's convention:
//   theta_w = theta_min + (i + 1/2) dtheta,  z_w = z_min + (j + 1/2) dz,  rho_w = R(i, j).
#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>

#include "climbcover/core/frame.hpp"
#include "climbcover/core/grid.hpp"
#include "climbcover/track/pose.hpp"

namespace climbcover::track {

struct PlanarState {
  double theta = 0;  // theta_1, rad, in [theta_min, theta_min + 2 pi)
  double z = 0;      // z_1, metres along the axis
  double psi = 0;    // rad, (-pi, pi]: 0 is +theta, pi/2 is +z (towards the tail)
  double rho = 0;    // rho_1, metres: not part of eq. (7) but the controller's set-point needs it
};

// How the unfolded arc between two points is measured, in eq. (7) and in the
// controller's set-point: as printed (rho_2 theta_2 - rho_1 theta_1), or as
// the arc at one radius.
enum class ArcFormula { paper, arc };

struct WaypointTarget {
  double theta = 0, z = 0, rho = 0;  // (theta_w, z_w, rho_w)
};

class PlanarFrame {
 public:
  static constexpr double kDefaultLever = 0.01;  // metres, see the header comment

  PlanarFrame() = default;
  // Throws std::invalid_argument for a lever that is not positive and finite.
  explicit PlanarFrame(const CylFrame& frame, double theta_min = -M_PI, double lever = kDefaultLever,
                       ArcFormula formula = ArcFormula::paper);

  const CylFrame& frame() const { return frame_; }
  double thetaMin() const { return theta_min_; }
  double lever() const { return lever_; }
  ArcFormula formula() const { return formula_; }

  // Eq. (7).
  PlanarState state(const Eigen::Vector3d& position, const Eigen::Quaterniond& orientation) const;
  PlanarState state(const Pose& pose) const { return state(pose.position, pose.orientation); }

  // Any angle into the grid's range [theta_min, theta_min + 2 pi).
  double wrapTheta(double theta) const;
  // The paper's seam adjustment: theta_2 plus or minus 2 pi, whichever puts
  // it within pi of theta_1 (theta_2 itself when it already is).
  static double adjustAcrossSeam(double theta_1, double theta_2);

 private:
  CylFrame frame_;
  double theta_min_ = -M_PI;
  double lever_ = kDefaultLever;
  ArcFormula formula_ = ArcFormula::paper;
};

// (theta_w, z_w, rho_w) of cell `c`. Throws InputError when the cell is
// outside the grid or has no surface (R is NaN).
WaypointTarget waypointTarget(const GridAssets& assets, CellIndex c);

}  // namespace climbcover::track
