#include "climbcover/segment/radius_guard.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace climbcover {

RadiusGuard checkRadius(const GridAssets& grid, const RadiusGuardSettings& s) {
  const GridGeometry& g = grid.geometry;
  RadiusGuard r;
  auto walkable = [&](std::size_t c) { return grid.labels.traversable(grid.label[c]) && std::isfinite(grid.radius[c]); };
  std::vector<std::uint8_t> suspect(g.cells(), 0);
  // Neighbour jumps: along theta (periodic) and along the axis.
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t c = g.index(i, j);
      if (!walkable(c)) continue;
      const std::size_t next[2] = {g.index(g.wrapRow(i + 1), j), j + 1 < g.j_max ? g.index(i, j + 1) : c};
      for (std::size_t n : next) {
        if (n == c || !walkable(n)) continue;
        const double d = std::abs(double(grid.radius[c]) - double(grid.radius[n]));
        r.max_jump = std::max(r.max_jump, d);
        if (d > s.max_jump) {
          ++r.jump_pairs;
          suspect[grid.radius[c] > grid.radius[n] ? c : n] = 1;
        }
      }
    }
  bool first = true;
  for (std::size_t c = 0; c < g.cells(); ++c) {
    if (!suspect[c]) continue;
    ++r.suspect_cells;
    const CellIndex ij = g.cell(c);
    const double th = g.theta(ij.i) * 180 / M_PI, z = g.axial(ij.j);
    r.theta_lo_deg = first ? th : std::min(r.theta_lo_deg, th);
    r.theta_hi_deg = first ? th : std::max(r.theta_hi_deg, th);
    r.z_lo = first ? z : std::min(r.z_lo, z);
    r.z_hi = first ? z : std::max(r.z_hi, z);
    first = false;
  }
  return r;
}

std::string RadiusGuard::warning() const {
  if (ok()) return {};
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%zu traversable cells of R jump off the skin (%zu neighbour pairs over the limit, largest %.2f m) at "
                "theta %.0f .. %.0f deg, axial %.2f .. %.2f m: an appendage is read as skin; "
                "use prepare --segment auto or geometry, or name its part in --rules",
                suspect_cells, jump_pairs, max_jump, theta_lo_deg, theta_hi_deg, z_lo, z_hi);
  return buf;
}

}  // namespace climbcover
