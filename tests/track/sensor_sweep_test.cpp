// The swept cells against hand-computed sets.
#include "climbcover/track/sensor_sweep.hpp"

#include <gtest/gtest.h>

#include "../support/error_of.hpp"
#include "track_test_util.hpp"

using namespace climbcover;
using namespace climbcover::testing;
using track::PlanarState;

namespace {
std::vector<CellIndex> sweptCells(const track::SensorSweep& s, const GridGeometry& g) {
  std::vector<CellIndex> out;
  for (std::size_t k = 0; k < g.cells(); ++k)
    if (s.swept()[k]) out.push_back(g.cell(k));
  return out;
}
}  // namespace

TEST(SensorSweep, StraightRowSweepsExactlyTheColumnsWithinHalfTheWidth) {
  const GridGeometry g = makeGeometry(48, 40);  // dz 0.24, rho 2.5 -> 0.327 m per row
  track::SensorSweep s(g, 0.6, 2.5);            // half 0.3: columns j-1..j+1 (0.24 < 0.3 < 0.48)
  PlanarState a{g.theta(5), g.axial(10), 0.0, 2.5};
  s.place(a);
  for (int i = 6; i <= 20; ++i) {  // in small steps, as the simulation moves it
    for (int k = 1; k <= 10; ++k) {
      PlanarState b = a;
      b.theta = g.theta(i - 1) + k * g.dtheta / 10;
      s.move(a, b);
      a = b;
    }
  }
  std::vector<CellIndex> expected;
  for (int i = 5; i <= 20; ++i)
    for (int j = 9; j <= 11; ++j) expected.push_back({i, j});
  EXPECT_EQ(sweptCells(s, g), expected);
}

TEST(SensorSweep, HalfTurnInPlaceSweepsTheDisk) {
  const GridGeometry g = makeGeometry(48, 40);
  track::SensorSweep s(g, 2.0, 2.5);
  const PlanarState a{g.theta(20), g.axial(20), 0.0, 2.5};
  PlanarState b = a;
  b.psi = M_PI - 1e-9;
  s.place(a);
  s.move(a, b);
  for (int i = 14; i <= 26; ++i)
    for (int j = 14; j <= 26; ++j) {
      const double d = std::hypot(2.5 * (g.theta(i) - a.theta), g.axial(j) - a.z);
      if (d < 1.0 - s.resolution()) {
        EXPECT_TRUE(s.swept()[g.index(i, j)]) << i << "," << j;
      } else if (d > 1.0 + s.resolution()) {
        EXPECT_FALSE(s.swept()[g.index(i, j)]) << i << "," << j;
      }
    }
}

TEST(SensorSweep, LineAcrossTheSeamMarksBothSides) {
  const GridGeometry g = makeGeometry(48, 40);
  track::SensorSweep s(g, 1.0, 2.5);  // half 0.5 m: one row each side of the seam and then some
  // 5 cm past the seam, heading +z: the line lies along theta.
  s.place({g.theta_min + 0.02, g.axial(8), M_PI / 2, 2.5});
  EXPECT_TRUE(s.swept()[g.index(0, 8)]);
  EXPECT_TRUE(s.swept()[g.index(1, 8)]);  // 0.44 m ahead
  EXPECT_TRUE(s.swept()[g.index(47, 8)]);
  EXPECT_FALSE(s.swept()[g.index(46, 8)]);  // 1.5 rows (0.49 m) + 5 cm behind: beyond 0.5 m
  EXPECT_FALSE(s.swept()[g.index(0, 9)]);
}

TEST(SensorSweep, CountsOnlyMaskedCellsAndRefusesZeroWidth) {
  const GridGeometry g = makeGeometry(12, 6);
  track::SensorSweep s(g, 0.3, 2.0);
  s.place({g.theta(3), g.axial(2), 0.0, 2.0});
  std::vector<std::uint8_t> mask(g.cells(), 0);
  EXPECT_EQ(s.countSwept(mask), 0u);
  mask[g.index(3, 2)] = 1;
  mask[g.index(3, 4)] = 1;
  EXPECT_EQ(s.countSwept(mask), 1u);
  EXPECT_NE(test::errorOf([&] { track::SensorSweep(g, 0.0, 2.0); }).find("--sensor-width"), std::string::npos);
}
