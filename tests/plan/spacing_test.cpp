#include "climbcover/plan/spacing.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// Skin distance along row i from column a to column b (a <= b).
double arc(const GridAssets& a, int i, int from, int to) {
  double d = 0;
  for (int j = from; j < to; ++j) {
    const double dr = a.radius[a.geometry.index(i, j + 1)] - a.radius[a.geometry.index(i, j)];
    d += std::sqrt(a.geometry.dz * a.geometry.dz + dr * dr);
  }
  return d;
}

double worstArc(const GridAssets& a, int from, int to) {
  double d = 0;
  for (int i = 0; i < a.geometry.i_max; ++i) d = std::max(d, arc(a, i, from, to));
  return d;
}

}  // namespace

TEST(Spacing, PaperLatticeIsEveryDeltaJ) {
  const GridGeometry g = makeGeometry(10, 20);
  const Lattice l = paperLattice(g, 3);
  EXPECT_EQ(l.columns, (std::vector<int>{0, 3, 6, 9, 12, 15, 18}));
  for (int j = 0; j < 20; ++j) EXPECT_EQ(l.previous[std::size_t(j)], j - 3);
}

TEST(Spacing, CylinderColumnsAreTheSensorWidthApart) {
  // 0.8 m sensor, 0.05 m overlap: 0.75 m, i.e. 3 columns of 0.24 m.
  const GridAssets a = cylinder(20, 40);
  const std::vector<std::uint8_t> b(a.geometry.cells(), 1);
  const Lattice l = sensorLattice(a, b, 0.75);
  ASSERT_GE(l.columns.size(), 2u);
  EXPECT_EQ(l.columns.front(), 1);  // within 0.375 - 0.12 m of column 0's centre
  for (std::size_t n = 1; n + 1 < l.columns.size(); ++n) EXPECT_EQ(l.columns[n] - l.columns[n - 1], 3);
  EXPECT_LE(l.columns.back() - l.columns[l.columns.size() - 2], 3);  // the last one may come early: the grid ends
  // The last column's footprint reaches the grid's end.
  EXPECT_LE(0.24 * (39 - l.columns.back()), 0.375 - 0.12 + 1e-9);
  EXPECT_EQ(l.previous[std::size_t(l.columns[2])], l.columns[1]);
  EXPECT_EQ(l.previous[std::size_t(l.columns[2] - 1)], l.columns[1]);
}

TEST(Spacing, FollowsTheSkinWhereItIsInclinedToTheAxis) {
  // A cone from 0.2 m to 3 m radius over the first 20 columns, then a barrel:
  // the skin distance between neighbours stays within the pitch and the
  // next column would exceed it, so columns crowd where the cone is steep.
  GridAssets a = cylinder(16, 60);
  const GridGeometry& g = a.geometry;
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) a.radius[g.index(i, j)] = float(j < 20 ? 0.2 + 2.8 * j / 20.0 : 3.0);
  const std::vector<std::uint8_t> b(g.cells(), 1);
  const double pitch = 0.75;
  const Lattice l = sensorLattice(a, b, pitch);
  for (std::size_t n = 1; n < l.columns.size(); ++n) {
    const int p = l.columns[n - 1], c = l.columns[n];
    EXPECT_LE(worstArc(a, p, c), pitch + 1e-9) << "columns " << p << ".." << c;
    if (c + 1 < g.j_max && n + 1 < l.columns.size()) {
      EXPECT_GT(worstArc(a, p, c + 1), pitch) << "not the farthest";
    }
  }
  int cone = 0, barrel = 0;
  for (int c : l.columns) (c < 20 ? cone : barrel)++;
  EXPECT_GT(cone, 20 / 3 + 1);     // steeper than the barrel's 3 columns apart
  EXPECT_LE(barrel, 40 / 3 + 1);
}
