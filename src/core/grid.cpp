#include "climbcover/core/grid.hpp"

#include <cmath>
#include <limits>

namespace climbcover {

int GridGeometry::rowOf(double theta) const {
  const double two_pi = 2.0 * M_PI;
  double t = std::fmod(theta - theta_min, two_pi);
  if (t < 0) t += two_pi;
  int i = int(std::floor(t / dtheta));
  return i >= i_max ? i_max - 1 : (i < 0 ? 0 : i);  // guards the t == 2 pi rounding edge
}

int GridGeometry::colOf(double z) const {
  const double f = std::floor((z - z_min) / dz);
  if (f < 0) return -1;
  if (f >= j_max) return j_max;
  return int(f);
}

bool GridGeometry::operator==(const GridGeometry& o) const {
  return i_max == o.i_max && j_max == o.j_max && dtheta == o.dtheta && dz == o.dz && theta_min == o.theta_min &&
         z_min == o.z_min;
}

GridGeometry GridGeometry::ring(int i_max, int j_max, double dz, double z_min, double theta_min) {
  GridGeometry g;
  g.i_max = i_max;
  g.j_max = j_max;
  g.dtheta = 2 * M_PI / i_max;
  g.dz = dz;
  g.theta_min = theta_min;
  g.z_min = z_min;
  return g;
}

void GridAssets::resize(const GridGeometry& g) {
  geometry = g;
  label.assign(g.cells(), label::kEmpty);
  radius.assign(g.cells(), std::numeric_limits<float>::quiet_NaN());
  normal.assign(g.cells() * 3, 0.0f);
}

Eigen::Vector3d GridAssets::point(int i, int j) const {
  return frame.toCartesian(radius[geometry.index(i, j)], geometry.theta(i), geometry.axial(j));
}

Eigen::Vector3d GridAssets::normalAt(int i, int j) const {
  const float* n = &normal[geometry.index(i, j) * 3];
  return {n[0], n[1], n[2]};
}

}  // namespace climbcover
