// The sweep's triangles in the skin's (theta, z) parameters (sweep.cpp): one
// inside test and the rows and columns of cells it can touch. Shared by the
// step-by-step sweep and the turn-in-place fan (turn_fan.hpp), which must
// test exactly the same triangles to count exactly the same hits.
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>

#include "climbcover/core/grid.hpp"

namespace climbcover::skin::detail {

struct Triangle {
  bool valid = false;
  double sign = 1, eps = 0, th0 = 0, th1 = 0, z0 = 0, z1 = 0;
  double ax = 0, ay = 0, bx = 0, by = 0, cx = 0, cy = 0;
  double dx0 = 0, dy0 = 0, dx1 = 0, dy1 = 0, dx2 = 0, dy2 = 0;
  int r0 = 0, r1 = -1, j0 = 0, j1 = -1;  // unwrapped rows, columns
  // Edge functions; the sign of the area decides the side. The same
  // doubles in the same order as written out with Eigen's x() and y().
  bool inside(double x, double y) const {
    const double e0 = sign * (dx0 * (y - ay) - dy0 * (x - ax));
    const double e1 = sign * (dx1 * (y - by) - dy1 * (x - bx));
    const double e2 = sign * (dx2 * (y - cy) - dy2 * (x - cx));
    return (x >= th0) & (x <= th1) & (y >= z0) & (y <= z1) & (e0 >= eps) & (e1 >= eps) & (e2 >= eps);
  }
  bool covers(int r, int j) const { return valid && r >= r0 && r <= r1 && j >= j0 && j <= j1; }
};

// Invalid (tests nothing) when degenerate or beyond the grid's axial ends.
inline Triangle makeTriangle(const GridGeometry& g, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                             const Eigen::Vector2d& c) {
  Triangle t;
  const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  const double scale = std::max({std::abs(b.x() - a.x()), std::abs(c.x() - a.x()), 1e-300}) *
                       std::max({std::abs(b.y() - a.y()), std::abs(c.y() - a.y()), 1e-300});
  if (!(std::abs(area2) > 1e-12 * scale)) return t;
  t.sign = area2 > 0 ? 1 : -1;
  t.eps = -1e-12 * std::abs(area2);
  t.th0 = std::min({a.x(), b.x(), c.x()}), t.th1 = std::max({a.x(), b.x(), c.x()});
  t.z0 = std::min({a.y(), b.y(), c.y()}), t.z1 = std::max({a.y(), b.y(), c.y()});
  t.j0 = std::max(0, int(std::floor((t.z0 - g.z_min) / g.dz)));
  t.j1 = std::min(g.j_max - 1, int(std::floor((t.z1 - g.z_min) / g.dz)));
  if (t.j0 > t.j1) return t;
  t.r0 = int(std::floor((t.th0 - g.theta_min) / g.dtheta)), t.r1 = int(std::floor((t.th1 - g.theta_min) / g.dtheta));
  t.ax = a.x(), t.ay = a.y(), t.bx = b.x(), t.by = b.y(), t.cx = c.x(), t.cy = c.y();
  t.dx0 = t.bx - t.ax, t.dy0 = t.by - t.ay, t.dx1 = t.cx - t.bx, t.dy1 = t.cy - t.by;
  t.dx2 = t.ax - t.cx, t.dy2 = t.ay - t.cy;
  t.valid = true;
  return t;
}

}  // namespace climbcover::skin::detail
