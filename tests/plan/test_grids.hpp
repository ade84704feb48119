// Grids for the plan tests: an ideal cylinder and seeded random obstacle
// layouts, built directly as GridAssets (no files).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "climbcover/core/grid.hpp"
#include "climbcover/plan/traversability.hpp"

namespace climbcover::testing {

inline GridGeometry makeGeometry(int i_max, int j_max, double dz = 0.24) {
  return GridGeometry::ring(i_max, j_max, dz);
}

// A fuselage cylinder of radius `radius` about the z axis, all fuselage.
inline GridAssets cylinder(int i_max, int j_max, double radius = 2.0, double dz = 0.24) {
  GridAssets a;
  a.resize(makeGeometry(i_max, j_max, dz));
  for (int i = 0; i < i_max; ++i) {
    const double t = a.geometry.theta(i);
    for (int j = 0; j < j_max; ++j) {
      const std::size_t k = a.geometry.index(i, j);
      a.label[k] = label::kFuselage;
      a.radius[k] = float(radius);
      a.normal[3 * k + 0] = float(std::cos(t));
      a.normal[3 * k + 1] = float(std::sin(t));
      a.normal[3 * k + 2] = 0.0f;
    }
  }
  return a;
}

// Paints a rectangle of `id`, rows wrapping across the seam.
inline void paintRect(GridAssets& a, int i0, int j0, int rows, int cols, LabelId id) {
  for (int di = 0; di < rows; ++di)
    for (int j = std::max(0, j0); j < std::min(a.geometry.j_max, j0 + cols); ++j)
      a.label[a.geometry.index(a.geometry.wrapRow(i0 + di), j)] = id;
}

// Seeded random obstacles: rectangles of hatch / wing / nose (not
// traversable) and windows (traversable), some across the seam.
inline GridAssets randomAssets(unsigned seed, int i_max, int j_max, int obstacles) {
  GridAssets a = cylinder(i_max, j_max);
  std::mt19937 rng(seed);
  const LabelId kinds[] = {label::kHatch, label::kWing, label::kNose, label::kWindow};
  for (int n = 0; n < obstacles; ++n) {
    const int rows = 1 + int(rng() % std::uint32_t(std::max(1, i_max / 6)));
    const int cols = 1 + int(rng() % std::uint32_t(std::max(1, j_max / 8)));
    const int i0 = int(rng() % std::uint32_t(i_max));
    const int j0 = int(rng() % std::uint32_t(j_max));
    paintRect(a, i0, j0, rows, cols, kinds[rng() % 4]);
  }
  return a;
}

// B grids straight from a seed (0 = obstacle), for the grid-level tests.
inline std::vector<std::uint8_t> randomMask(unsigned seed, const GridGeometry& g, double obstacle_fraction) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution obstacle(obstacle_fraction);
  std::vector<std::uint8_t> b(g.cells());
  for (auto& v : b) v = obstacle(rng) ? 0 : 1;
  return b;
}

// A hand-made Traversability from an ASCII picture (row i = line i, column
// j = character j): '.' free, a digit the obstacle id in O. Lets Algorithm 1
// be tested on an exact layout without the dilation in the way.
inline Traversability fromPicture(const std::vector<std::string>& rows, int delta_j) {
  Traversability t;
  t.geometry = makeGeometry(int(rows.size()), int(rows.front().size()));
  t.delta_j = delta_j;
  const std::size_t n = t.geometry.cells();
  t.traversable.assign(n, 1);
  t.free.assign(n, 0);
  t.obstacle.assign(n, 0);
  t.region.assign(n, 0);
  for (int i = 0; i < t.geometry.i_max; ++i) {
    for (int j = 0; j < t.geometry.j_max; ++j) {
      const char c = rows[std::size_t(i)][std::size_t(j)];
      const std::size_t k = t.geometry.index(i, j);
      if (c == '.') {
        t.free[k] = 1;
      } else {
        t.obstacle[k] = c - '0';
        t.obstacles = std::max(t.obstacles, c - '0');
      }
    }
  }
  return t;
}

}  // namespace climbcover::testing
