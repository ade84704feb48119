// Analytic skins for the coverage tests: grids of a surface of revolution
// R(z) (cylinder, cone), optionally with a rectangular hatch, and poses on them.
#pragma once
#include <cmath>
#include <functional>

#include "climbcover/core/grid.hpp"
#include "climbcover/coverage/sweep.hpp"

namespace climbcover::coverage::testing {

struct Hatch {
  double theta0 = 0, theta1 = 0, z0 = 0, z1 = 0;  // cells whose centre lies inside are hatch
};

inline GridAssets revolution(int i_max, int j_max, double dz, const std::function<double(double)>& radius,
                             const Hatch* hatch = nullptr) {
  GridAssets a;
  a.resize(GridGeometry::ring(i_max, j_max, dz));
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t c = g.index(i, j);
      const double th = g.theta(i), z = g.axial(j);
      const double r = radius(z), slope = (radius(z + 1e-6) - radius(z - 1e-6)) / 2e-6;
      a.radius[c] = float(r);
      a.label[c] = label::kFuselage;
      if (hatch && th > hatch->theta0 && th < hatch->theta1 && z > hatch->z0 && z < hatch->z1) a.label[c] = label::kHatch;
      const Eigen::Vector3d n = (a.frame.radial(th) - slope * a.frame.ez()).normalized();
      for (int k = 0; k < 3; ++k) a.normal[3 * c + std::size_t(k)] = float(n[k]);
    }
  return a;
}

// A pose on the surface of revolution at (theta, z) heading along `dir_theta`
// (+1/-1: along +theta / -theta) or, with dir_theta 0, along +z (dir_z).
inline SensorPose poseAt(const GridAssets& a, const std::function<double(double)>& radius, double theta, double z,
                         double dir_theta, double dir_z, bool scan) {
  const double r = radius(z), slope = (radius(z + 1e-6) - radius(z - 1e-6)) / 2e-6;
  SensorPose p;
  p.position = a.frame.toCartesian(r, theta, z);
  p.normal = (a.frame.radial(theta) - slope * a.frame.ez()).normalized();
  const Eigen::Vector3d e_theta = -std::sin(theta) * a.frame.ex() + std::cos(theta) * a.frame.ey();
  p.heading = dir_theta * e_theta + dir_z * (a.frame.ez() + slope * a.frame.radial(theta));
  p.scan = scan;
  return p;
}

}  // namespace climbcover::coverage::testing
