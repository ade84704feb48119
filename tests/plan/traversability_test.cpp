#include "climbcover/plan/traversability.hpp"

#include <gtest/gtest.h>

#include <climits>
#include <deque>
#include <limits>

#include "climbcover/core/error.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// Brute-force oracle of the periodic dilation: free when traversable and
// every non-traversable cell is farther than r, distance wrapping in i.
std::vector<std::uint8_t> bruteFree(const GridGeometry& g, const std::vector<std::uint8_t>& b, int r) {
  std::vector<std::uint8_t> out(g.cells(), 0);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      if (!b[g.index(i, j)]) continue;
      bool ok = true;
      for (int oi = 0; oi < g.i_max && ok; ++oi)
        for (int oj = 0; oj < g.j_max && ok; ++oj) {
          if (b[g.index(oi, oj)]) continue;
          const int di = std::min(std::abs(oi - i), g.i_max - std::abs(oi - i)), dj = oj - j;
          if (di * di + dj * dj <= r * r) ok = false;
        }
      out[g.index(i, j)] = ok;
    }
  return out;
}

// Breadth-first labelling in row-major order of first cells, 8-neighbours,
// optionally wrapping rows across the seam: the oracle for both O and the regions.
std::vector<std::int32_t> bruteComponents(const GridGeometry& g, const std::vector<std::uint8_t>& mask, bool wrap) {
  std::vector<std::int32_t> id(g.cells(), 0);
  int next = 0;
  for (std::size_t seed = 0; seed < g.cells(); ++seed) {
    if (!mask[seed] || id[seed]) continue;
    id[seed] = ++next;
    std::deque<std::size_t> q{seed};
    while (!q.empty()) {
      const CellIndex c = g.cell(q.front());
      q.pop_front();
      for (int di = -1; di <= 1; ++di)
        for (int dj = -1; dj <= 1; ++dj) {
          int i = c.i + di;
          const int j = c.j + dj;
          if (j < 0 || j >= g.j_max) continue;
          if (wrap) i = g.wrapRow(i);
          if (i < 0 || i >= g.i_max) continue;
          const std::size_t k = g.index(i, j);
          if (mask[k] && !id[k]) {
            id[k] = next;
            q.push_back(k);
          }
        }
    }
  }
  return id;
}

// The same oracle for large grids: paints the disk around every obstacle
// cell that has a traversable 4-neighbour (the nearest obstacle cell to any
// outside cell is one of those).
std::vector<std::uint8_t> paintedFree(const GridGeometry& g, const std::vector<std::uint8_t>& b, int r) {
  std::vector<std::uint8_t> blocked(g.cells(), 0);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      if (b[g.index(i, j)]) continue;
      blocked[g.index(i, j)] = 1;
      const bool edge = (j > 0 && b[g.index(i, j - 1)]) || (j + 1 < g.j_max && b[g.index(i, j + 1)]) ||
                        b[g.index(g.wrapRow(i - 1), j)] || b[g.index(g.wrapRow(i + 1), j)];
      if (!edge) continue;
      for (int di = -r; di <= r; ++di)
        for (int dj = -r; dj <= r; ++dj)
          if (di * di + dj * dj <= r * r && j + dj >= 0 && j + dj < g.j_max)
            blocked[g.index(g.wrapRow(i + di), j + dj)] = 1;
    }
  std::vector<std::uint8_t> free(g.cells());
  for (std::size_t k = 0; k < free.size(); ++k) free[k] = !blocked[k];
  return free;
}

}  // namespace

TEST(Traversability, NoObstacleLeavesEverythingFree) {
  const Traversability t = computeTraversability(cylinder(20, 15), 3);
  EXPECT_EQ(t.freeCells(), 300u);
  EXPECT_EQ(t.traversableCells(), 300u);
  EXPECT_EQ(t.obstacles, 0);
  EXPECT_EQ(t.regions, 1);
  EXPECT_EQ(t.largestRegion(), 1);
}

TEST(Traversability, DilationIsTheEuclideanDiskWrappedInTheta) {
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GridGeometry g = makeGeometry(17 + int(seed % 5), 23);
    const auto b = randomMask(seed, g, 0.03);
    for (int r : {1, 2, 4}) {
      const Traversability t = computeTraversability(g, b, r);
      EXPECT_EQ(t.free, bruteFree(g, b, r)) << "seed " << seed << " r " << r;
    }
  }
}

TEST(Traversability, DilationIsExactAtLargeDistances) {
  // A half-plane edge on a large grid: far from it the squared distances
  // reach millions, where a float distance transform rounds the envelope of
  // its parabolas and lets cells at exactly delta_j through. Cells at
  // distance delta_j must be blocked and those beyond free, in every column.
  const int r = 40;
  GridAssets a = cylinder(1800, 3000);
  paintRect(a, 100, 0, 300, 1500, label::kWing);  // rows 100..399, columns 0..1499
  const Traversability t = computeTraversability(a, r);
  int wrong = 0;
  for (int j = 0; j < 1500 - r; ++j) {
    wrong += t.isFree(399 + r, j) || !t.isFree(400 + r, j);
    wrong += t.isFree(100 - r, j) || !t.isFree(100 - r - 1, j);
  }
  for (int i = 100; i < 400; ++i) wrong += t.isFree(i, 1499 + r) || !t.isFree(i, 1500 + r);
  EXPECT_EQ(wrong, 0);
}

TEST(Traversability, DilationIsExactOnWideGrids) {
  // Beyond 4096 columns the squared column index no longer fits a float's
  // mantissa: a float distance transform (OpenCV's "precise" one) then picks
  // the wrong parabola here and there and reports cells at exactly delta_j
  // as farther (seen on a 1 cm wide-body grid). Random rectangles on a
  // 5000-column grid, against the painted-disk oracle.
  const int r = 40;
  GridAssets a = cylinder(160, 5000);
  std::mt19937 rng(4);
  for (int n = 0; n < 24; ++n) {
    const int i0 = int(rng() % 160), j0 = int(rng() % 5000), rows = 1 + int(rng() % 40), cols = 1 + int(rng() % 300);
    paintRect(a, i0, j0, rows, cols, label::kHatch);
  }
  const Traversability t = computeTraversability(a, r);
  EXPECT_EQ(t.free, paintedFree(a.geometry, t.traversable, r));
}

TEST(Traversability, ObstacleNearTheSeamBlocksBothSides) {
  const int r = 3;
  // Just below +pi (last row): blocks the first rows, above -pi.
  GridAssets a = cylinder(40, 30);
  a.label[a.geometry.index(39, 15)] = label::kHatch;
  Traversability t = computeTraversability(a, r);
  EXPECT_FALSE(t.isFree(39, 15));
  EXPECT_FALSE(t.isFree(0, 15));
  EXPECT_FALSE(t.isFree(2, 15));   // 3 rows away across the seam
  EXPECT_TRUE(t.isFree(3, 15));    // 4 rows away
  EXPECT_FALSE(t.isFree(1, 13));   // 2^2 + 2^2 <= 9
  EXPECT_TRUE(t.isFree(2, 13));    // 3^2 + 2^2 > 9
  EXPECT_FALSE(t.isFree(36, 15));
  EXPECT_TRUE(t.isFree(35, 15));
  // Just above -pi (row 0): blocks the last rows.
  a = cylinder(40, 30);
  a.label[a.geometry.index(0, 15)] = label::kWing;
  t = computeTraversability(a, r);
  EXPECT_FALSE(t.isFree(37, 15));
  EXPECT_TRUE(t.isFree(36, 15));
  EXPECT_FALSE(t.isFree(3, 15));
  EXPECT_TRUE(t.isFree(4, 15));
  // Only one obstacle, seen from both sides of the seam.
  EXPECT_EQ(t.obstacles, 1);
  EXPECT_EQ(t.obstacleAt(0, 15), t.obstacleAt(38, 15));
}

TEST(Traversability, GridEndsAreNotObstacles) {
  GridAssets a = cylinder(30, 20);
  const Traversability t = computeTraversability(a, 4);
  for (int i = 0; i < 30; ++i) {
    EXPECT_TRUE(t.isFree(i, 0));
    EXPECT_TRUE(t.isFree(i, 19));
  }
}

TEST(Traversability, ObstaclePiecesTouchingAcrossTheSeamAreOneObstacle) {
  // Two pieces: rows 0..1 and rows 28..29 of a 30-row grid, columns 5..8,
  // plus a separate piece far from the seam.
  GridAssets a = cylinder(30, 40);
  paintRect(a, 28, 5, 4, 4, label::kWing);  // wraps: rows 28, 29, 0, 1
  paintRect(a, 14, 30, 2, 2, label::kHatch);
  // And a diagonal contact: row 29 col 20 against row 0 col 21.
  a.label[a.geometry.index(29, 20)] = label::kHatch;
  a.label[a.geometry.index(0, 21)] = label::kHatch;
  const Traversability t = computeTraversability(a, 0);  // no dilation: the contacts stay as painted
  EXPECT_EQ(t.obstacleAt(0, 6), t.obstacleAt(29, 6));
  EXPECT_EQ(t.obstacleAt(29, 20), t.obstacleAt(0, 21));
  EXPECT_NE(t.obstacleAt(0, 6), t.obstacleAt(15, 31));
  EXPECT_NE(t.obstacleAt(0, 6), t.obstacleAt(0, 21));
  EXPECT_EQ(t.obstacles, 3);
}

TEST(Traversability, ComponentsMatchBreadthFirstLabelling) {
  for (unsigned seed = 100; seed < 115; ++seed) {
    const GridGeometry g = makeGeometry(25, 31);
    const auto b = randomMask(seed, g, 0.015 + 0.01 * (seed % 3));
    const Traversability t = computeTraversability(g, b, 1 + int(seed % 2));
    std::vector<std::uint8_t> blocked(g.cells());
    for (std::size_t k = 0; k < g.cells(); ++k) blocked[k] = !t.free[k];
    // Ids are numbered in row-major order of first cells, so equal arrays
    // mean the same partition with the same numbering.
    EXPECT_EQ(t.obstacle, bruteComponents(g, blocked, /*wrap=*/true)) << seed;
    EXPECT_EQ(t.region, bruteComponents(g, t.free, /*wrap=*/false)) << seed;
    std::size_t sum = 0;
    for (int r = 1; r <= t.regions; ++r) sum += t.region_cells[std::size_t(r)];
    EXPECT_EQ(sum, t.freeCells());
  }
}

TEST(Traversability, FreeRegionsAreNotJoinedAcrossTheSeam) {
  // A band of obstacles around the middle rows splits the free space into
  // the rows near -pi and the rows near +pi: on the aircraft they touch, but
  // the robot may not cross the seam, so they are two regions.
  GridAssets a = cylinder(40, 25);
  paintRect(a, 18, 0, 4, 25, label::kWing);
  const Traversability t = computeTraversability(a, 2);
  EXPECT_EQ(t.regions, 2);
  EXPECT_NE(t.regionAt({0, 5}), t.regionAt({39, 5}));
  EXPECT_EQ(t.obstacles, 1);
}

TEST(Traversability, LabelsDecideTraversability) {
  GridAssets a = cylinder(20, 20);
  a.label[a.geometry.index(5, 5)] = label::kWindow;  // traversable
  a.label[a.geometry.index(15, 15)] = label::kEmpty;  // no surface: an obstacle
  a.radius[a.geometry.index(15, 15)] = std::numeric_limits<float>::quiet_NaN();
  const Traversability t = computeTraversability(a, 1);
  EXPECT_TRUE(t.traversable[a.geometry.index(5, 5)]);
  EXPECT_TRUE(t.isFree(5, 5));
  EXPECT_FALSE(t.traversable[a.geometry.index(15, 15)]);
  EXPECT_EQ(t.obstacles, 1);
}

TEST(Traversability, BrokenAssetsAreInputErrors) {
  GridAssets a = cylinder(10, 10);
  a.radius[a.geometry.index(3, 4)] = std::numeric_limits<float>::quiet_NaN();
  try {
    computeTraversability(a, 1);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("(3, 4)"), std::string::npos) << e.what();
  }
  GridAssets b = cylinder(10, 10);
  b.label.pop_back();
  EXPECT_THROW(computeTraversability(b, 1), InputError);
}
