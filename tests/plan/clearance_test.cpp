#include "climbcover/plan/clearance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "climbcover/core/error.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// A radius that grows 10x along the axis (0.3 m at the nose end, 3 m at the
// other), the case where a disk in cells is far from a circle in metres.
std::vector<float> taperedRadius(const GridGeometry& g, double r0 = 0.3, double r1 = 3.0) {
  std::vector<float> r(g.cells());
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) r[g.index(i, j)] = float(r0 + (r1 - r0) * j / std::max(1, g.j_max - 1));
  return r;
}

// The definition, by brute force over every obstacle cell.
std::vector<std::uint8_t> bruteForce(const GridGeometry& g, const std::vector<std::uint8_t>& b,
                                     const std::vector<float>& radius, double clearance) {
  std::vector<std::uint8_t> free(g.cells(), 0);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t k = g.index(i, j);
      if (!b[k]) continue;
      bool blocked = false;
      for (int oi = 0; oi < g.i_max && !blocked; ++oi)
        for (int oj = 0; oj < g.j_max && !blocked; ++oj) {
          if (b[g.index(oi, oj)]) continue;
          const int rows = std::min(std::abs(i - oi), g.i_max - std::abs(i - oi));  // around the ring
          const double across = double(radius[k]) * g.dtheta * rows, along = g.dz * (j - oj);
          blocked = across * across + along * along <= clearance * clearance;
        }
      free[k] = blocked ? 0 : 1;
    }
  return free;
}

}  // namespace

TEST(Clearance, MatchesBruteForceWhereTheRadiusVaries10x) {
  int checked = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const GridGeometry g = makeGeometry(20 + int(seed * 7 % 40), 15 + int(seed * 11 % 30), seed % 2 ? 0.24 : 0.1);
    const std::vector<std::uint8_t> b = randomMask(seed, g, 0.01 + 0.02 * (seed % 4));
    const std::vector<float> r = taperedRadius(g);
    for (double c : {0.0, 0.1, 0.3, 0.55, 1.3}) {
      SCOPED_TRACE("seed " + std::to_string(seed) + " clearance " + std::to_string(c));
      const std::vector<std::uint8_t> got = clearanceFree(g, b, r, c);
      ASSERT_EQ(got, bruteForce(g, b, r, c));
      ++checked;
    }
  }
  EXPECT_EQ(checked, 60);
}

TEST(Clearance, IsACircleInMetresAtEveryRadius) {
  // One obstacle cell in each of two columns, far apart on a tapered grid:
  // the blocked rows beside it reach `clearance` in metres, so many more
  // rows where the radius is small.
  const GridGeometry g = makeGeometry(200, 60, 0.24);
  std::vector<std::uint8_t> b(g.cells(), 1);
  const std::vector<float> r = taperedRadius(g);
  const int narrow = 5, wide = 55;
  b[g.index(100, narrow)] = 0;
  b[g.index(100, wide)] = 0;
  const double c = 0.3;
  const std::vector<std::uint8_t> free = clearanceFree(g, b, r, c);
  for (int j : {narrow, wide}) {
    int blocked = 0;
    for (int i = 101; i < 200 && !free[g.index(i, j)]; ++i) ++blocked;
    const double across = r[g.index(100, j)] * g.dtheta;
    EXPECT_EQ(blocked, int(std::floor(c / across))) << "column " << j;
    EXPECT_LE(blocked * across, c);
    EXPECT_GT((blocked + 1) * across, c);
  }
  // Along the axis the reach is floor(0.3 / 0.24) = 1 column either way.
  EXPECT_FALSE(free[g.index(100, wide - 1)]);
  EXPECT_TRUE(free[g.index(100, wide - 2)]);
}

TEST(Clearance, SeesAcrossTheSeamAndZeroKeepsB) {
  const GridGeometry g = makeGeometry(50, 10, 0.24);
  std::vector<std::uint8_t> b(g.cells(), 1);
  b[g.index(0, 5)] = 0;
  const std::vector<float> r(g.cells(), 2.0f);  // 2 m: 0.25 m per row
  const std::vector<std::uint8_t> free = clearanceFree(g, b, r, 0.3);
  EXPECT_FALSE(free[g.index(g.i_max - 1, 5)]);  // 0.25 m away, across the seam
  EXPECT_TRUE(free[g.index(g.i_max - 2, 5)]);   // 0.5 m
  EXPECT_EQ(clearanceFree(g, b, r, 0.0), b);
}

TEST(Clearance, BadValuesNameTheOption) {
  const GridGeometry g = makeGeometry(10, 10);
  const std::vector<std::uint8_t> b(g.cells(), 1);
  const std::vector<float> r(g.cells(), 1.0f);
  for (double c : {-0.1, double(NAN), double(INFINITY)}) {
    try {
      clearanceFree(g, b, r, c);
      ADD_FAILURE() << "no error for " << c;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--clearance"), std::string::npos);
    }
  }
}
