// The fuselage surface as the tracking simulation sees it: the grid's R and
// N layers (paper section 3.2, Fig. 9) interpolated bilinearly between cell
// centres, so that a robot moving continuously on the unfolded plane has a
// continuous 3D pose. At a cell centre the surface is exactly the cell's
// waypoint (eq. 1: origin + R (cos theta ex + sin theta ey) + z ez).
//
// Interpolation wraps across the seam (the skin is continuous there; only
// the robot may not drive across) and clamps beyond the first and last
// columns. Cells without surface (R NaN) are left out of the weights.
#pragma once
#include <Eigen/Core>

#include "climbcover/core/grid.hpp"
#include "climbcover/track/planar_state.hpp"
#include "climbcover/track/pose.hpp"

namespace climbcover::track {

class UnfoldedSurface {
 public:
  // Keeps a reference to `assets`, which must outlive the surface.
  explicit UnfoldedSurface(const GridAssets& assets, double lever = PlanarFrame::kDefaultLever,
                           ArcFormula formula = ArcFormula::paper);

  const GridAssets& assets() const { return *assets_; }
  const PlanarFrame& planar() const { return planar_; }

  // R at (theta, z); NaN only when no cell around has a surface.
  double rho(double theta, double z) const;
  // Unit outward normal at (theta, z) (the radial direction where N is missing).
  Eigen::Vector3d normal(double theta, double z) const;
  Eigen::Vector3d point(double theta, double z) const;
  // The unit 3D direction in which the point moves when (arc, z) moves along
  // (cos psi, sin psi): cos(psi) dS/(R dtheta) + sin(psi) dS/dz, tangent to
  // the surface of R (so it carries R's slope, the radial part eq. (7) sees).
  Eigen::Vector3d heading(double theta, double z, double psi) const;
  // The 3D pose of a planar state: on the surface, x axis along heading()
  // (the way the robot actually moves), z axis the normal N made
  // orthogonal to it. The inverse of eq. (7) (PlanarFrame::state): exact
  // with ArcFormula::arc to first order in the lever, and with the paper's
  // formula wherever R is constant along the heading.
  Pose pose(double theta, double z, double psi) const;
  Pose pose(const PlanarState& s) const { return pose(s.theta, s.z, s.psi); }

 private:
  struct Corners {
    int i[2], j[2];
    double w[2][2];
  };
  Corners corners(double theta, double z) const;

  const GridAssets* assets_;
  PlanarFrame planar_;
};

}  // namespace climbcover::track
