// The cylindrical frame of the unfolding (paper section 3.2).
//
// ez is the fuselage axis, ey the "up" direction made orthogonal to ez and
// ex = ey x ez, so (ex, ey, ez) is right-handed and
//   theta = atan2(ey.(p-o), ex.(p-o)),   rho = |(p-o) - (ez.(p-o)) ez|,
//   axial = ez.(p-o).
// theta = +pi/2 is the top of the aircraft and -pi/2 the bottom, as in the paper.
#pragma once
#include <Eigen/Core>

namespace climbcover {

struct Cylindrical {
  double rho = 0, theta = 0, axial = 0;
};

class CylFrame {
 public:
  CylFrame() = default;
  // `axis` and `up` need not be unit or orthogonal; `up` must not be parallel
  // to `axis` (throws std::invalid_argument).
  CylFrame(const Eigen::Vector3d& origin, const Eigen::Vector3d& axis, const Eigen::Vector3d& up);

  const Eigen::Vector3d& origin() const { return o_; }
  const Eigen::Vector3d& ex() const { return ex_; }
  const Eigen::Vector3d& ey() const { return ey_; }
  const Eigen::Vector3d& ez() const { return ez_; }

  Cylindrical toCylindrical(const Eigen::Vector3d& p) const;
  Eigen::Vector3d toCartesian(double rho, double theta, double axial) const;
  // Outward radial unit direction at angle theta.
  Eigen::Vector3d radial(double theta) const;

 private:
  Eigen::Vector3d o_{0, 0, 0}, ex_{1, 0, 0}, ey_{0, 1, 0}, ez_{0, 0, 1};
};

}  // namespace climbcover
