#include "climbcover/plan/spacing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace climbcover {
namespace {

constexpr int kNone = -(1 << 30);

void fillPrevious(Lattice& l, int j_max) {
  l.previous.assign(std::size_t(j_max), kNone);
  std::size_t n = 0;
  for (int j = 0; j < j_max; ++j) {
    while (n < l.columns.size() && l.columns[n] < j) ++n;
    l.previous[std::size_t(j)] = n > 0 ? l.columns[n - 1] : kNone;
  }
}

}  // namespace

Lattice paperLattice(const GridGeometry& g, int delta_j) {
  Lattice l;
  for (int j = 0; j < g.j_max; j += std::max(1, delta_j)) l.columns.push_back(j);
  l.previous.resize(std::size_t(g.j_max));
  for (int j = 0; j < g.j_max; ++j) l.previous[std::size_t(j)] = j - delta_j;
  return l;
}

Lattice sensorLattice(const GridAssets& a, const std::vector<std::uint8_t>& traversable, double pitch) {
  const GridGeometry& g = a.geometry;
  Lattice l;
  if (g.j_max == 0) return l;
  // s[j]: skin distance from column 0 to column j, the largest step of any
  // row where both cells are traversable surface.
  std::vector<double> s(std::size_t(g.j_max), 0.0);
  for (int j = 0; j + 1 < g.j_max; ++j) {
    double step = g.dz;
    for (int i = 0; i < g.i_max; ++i) {
      const std::size_t k0 = g.index(i, j), k1 = g.index(i, j + 1);
      if (!traversable[k0] || !traversable[k1]) continue;
      const double r0 = a.radius[k0], r1 = a.radius[k1];
      if (!std::isfinite(r0) || !std::isfinite(r1)) continue;
      step = std::max(step, std::hypot(g.dz, r1 - r0));
    }
    s[std::size_t(j) + 1] = s[std::size_t(j)] + step;
  }
  const double edge = std::max(0.0, pitch / 2 - g.dz / 2);
  const double end = s.back();
  // The farthest column within `d` of s[from] (at least from + 1).
  const auto farthest = [&](int from, double d) {
    const auto it = std::upper_bound(s.begin() + from, s.end(), s[std::size_t(from)] + d + 1e-9);
    return std::max(from + 1, int(it - s.begin()) - 1);
  };
  int c = std::min(g.j_max - 1, std::max(0, int(std::upper_bound(s.begin(), s.end(), edge + 1e-9) - s.begin()) - 1));
  l.columns.push_back(c);
  while (end - s[std::size_t(c)] > edge + 1e-9 && c + 1 < g.j_max) {
    c = std::min(g.j_max - 1, farthest(c, pitch));
    l.columns.push_back(c);
  }
  fillPrevious(l, g.j_max);
  return l;
}

}  // namespace climbcover
