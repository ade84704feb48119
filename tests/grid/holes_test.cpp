#include "climbcover/grid/holes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

using namespace climbcover;

namespace {

const float kNaN = std::numeric_limits<float>::quiet_NaN();

// 40 x 30 fuselage cells with R linear in i and j, normal +z.
GridAssets linear() {
  const GridGeometry g = GridGeometry::ring(40, 30, 0.24);
  GridAssets a;
  a.resize(g);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const std::size_t c = g.index(i, j);
      a.label[c] = label::kFuselage;
      a.radius[c] = float(3.0 + 0.01 * i + 0.02 * j);
      a.normal[3 * c + 2] = 1;
    }
  return a;
}

void erase(GridAssets& a, int i0, int i1, int j0, int j1) {
  for (int i = i0; i <= i1; ++i)
    for (int j = j0; j <= j1; ++j) {
      const std::size_t c = a.geometry.index(a.geometry.wrapRow(i), j);
      a.label[c] = label::kEmpty;
      a.radius[c] = kNaN;
      a.normal[3 * c + 2] = 0;
    }
}

}  // namespace

TEST(FillHoles, SingleMissingCellIsInterpolated) {
  GridAssets a = linear();
  erase(a, 10, 10, 12, 12);
  // Tilt one neighbour's normal: the fill blends and renormalises.
  a.normal[3 * a.geometry.index(11, 12) + 0] = 1;
  const HoleReport r = fillHoles(a);
  EXPECT_EQ(r.holes_filled, 1u);
  EXPECT_EQ(r.holes_left_empty, 0u);
  const std::size_t c = a.geometry.index(10, 12);
  EXPECT_EQ(a.label[c], label::kFuselage);
  EXPECT_NEAR(a.radius[c], 3.0 + 0.10 + 0.24, 1e-6);  // exact on a linear surface
  const Eigen::Vector3d n = a.normalAt(10, 12);
  EXPECT_NEAR(n.norm(), 1, 1e-6);
  EXPECT_GT(n.x(), 0);
  EXPECT_GT(n.z(), n.x());
}

TEST(FillHoles, RunsUpToMaxGapAreBridgedLongerOnesAreNot) {
  GridAssets a = linear();
  erase(a, 5, 8, 3, 8);     // 4 rows (bridged along theta) x 6 columns (not along the axis)
  erase(a, 20, 24, 3, 8);   // 5 x 6: bridged in neither direction
  const HoleReport r = fillHoles(a);
  EXPECT_EQ(r.holes_filled, 24u);
  EXPECT_EQ(r.holes_left_empty, 30u);
  for (int i = 5; i <= 8; ++i)
    for (int j = 3; j <= 8; ++j) EXPECT_NEAR(a.radius[a.geometry.index(i, j)], 3.0 + 0.01 * i + 0.02 * j, 1e-6);
  for (int i = 20; i <= 24; ++i)
    for (int j = 3; j <= 8; ++j) {
      EXPECT_EQ(a.label[a.geometry.index(i, j)], label::kEmpty);
      EXPECT_TRUE(std::isnan(a.radius[a.geometry.index(i, j)]));
    }
  // A larger max_gap bridges the second block too.
  GridAssets b = linear();
  erase(b, 20, 24, 3, 8);
  HoleSettings wide;
  wide.max_gap = 5;
  EXPECT_EQ(fillHoles(b, wide).holes_filled, 30u);
}

TEST(FillHoles, LargeMissingRegionStaysEmptyAndKeepsItsSize) {
  GridAssets a = linear();
  erase(a, 10, 19, 10, 19);
  const HoleReport r = fillHoles(a);
  EXPECT_EQ(r.holes_filled, 0u);
  EXPECT_EQ(r.holes_left_empty, 100u);  // not eroded from its border
}

TEST(FillHoles, ThetaIsPeriodic) {
  GridAssets a = linear();
  for (int i = 0; i < a.geometry.i_max; ++i)
    for (int j = 0; j < a.geometry.j_max; ++j) a.radius[a.geometry.index(i, j)] = 3.0f;
  erase(a, -1, 0, 5, 14);  // rows 39 and 0, 10 columns: bridged only over the seam
  EXPECT_EQ(fillHoles(a).holes_filled, 20u);
  EXPECT_EQ(a.radius[a.geometry.index(0, 9)], 3.0f);
  EXPECT_EQ(a.radius[a.geometry.index(39, 9)], 3.0f);
}

TEST(FillHoles, AxisIsNotPeriodicAndOpenEndsAreNotBridged) {
  GridAssets a = linear();
  erase(a, 0, 39, 0, 1);  // the first two columns, all the way round
  const HoleReport r = fillHoles(a);
  EXPECT_EQ(r.holes_filled, 0u);
  EXPECT_EQ(r.holes_left_empty, 80u);
}

TEST(FillHoles, LabelIsTheNeighboursMajorityTiesToTheObstacle) {
  GridAssets a = linear();
  const GridGeometry& g = a.geometry;
  erase(a, 10, 10, 10, 10);
  for (int j = 9; j <= 11; ++j) a.label[g.index(9, j)] = label::kHatch;
  a.label[g.index(10, 9)] = label::kHatch;  // 4 hatch, 4 fuselage around
  fillHoles(a);
  EXPECT_EQ(a.label[g.index(10, 10)], label::kHatch);

  GridAssets b = linear();
  erase(b, 10, 10, 10, 10);
  for (int j = 9; j <= 11; ++j) b.label[g.index(9, j)] = label::kWindow;  // 3 window, 5 fuselage
  fillHoles(b);
  EXPECT_EQ(b.label[g.index(10, 10)], label::kFuselage);
}

TEST(FillHoles, LabelledCellsWithoutSurfaceOnlyGetRadius) {
  GridAssets a = linear();
  const GridGeometry& g = a.geometry;
  erase(a, 10, 11, 10, 10);
  a.label[g.index(10, 10)] = label::kWing;  // skin enclosed by a footprint, no skin sampled
  erase(a, 20, 29, 10, 19);
  a.label[g.index(25, 15)] = label::kWing;  // same, far from any surface
  const HoleReport r = fillHoles(a);
  EXPECT_EQ(a.label[g.index(10, 10)], label::kWing);
  EXPECT_NEAR(a.radius[g.index(10, 10)], 3.0 + 0.10 + 0.20, 1e-6);
  EXPECT_EQ(r.radius_filled, 1u);
  EXPECT_EQ(r.holes_filled, 1u);
  EXPECT_EQ(r.labelled_without_radius, 1u);
  EXPECT_EQ(r.holes_left_empty, 99u);
}

TEST(FillHoles, NoTraversableCellIsLeftWithoutRadius) {
  GridAssets a = linear();
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 99);
  for (std::size_t c = 0; c < a.geometry.cells(); ++c) {
    const int p = pick(rng);
    if (p < 30) {
      a.label[c] = label::kEmpty;
      a.radius[c] = kNaN;
    } else if (p < 40) {
      a.label[c] = label::kWindow;
    } else if (p < 45) {
      a.label[c] = label::kWing;
      a.radius[c] = kNaN;
    }
  }
  const HoleReport r = fillHoles(a);
  EXPECT_GT(r.holes_filled, 0u);
  for (std::size_t c = 0; c < a.geometry.cells(); ++c) {
    if (a.labels.traversable(a.label[c])) {
      EXPECT_TRUE(std::isfinite(a.radius[c])) << c;
    }
    if (a.label[c] == label::kEmpty) {
      EXPECT_TRUE(std::isnan(a.radius[c])) << c;
    }
  }
}

TEST(FillHoles, RejectsAZeroGap) {
  GridAssets a = linear();
  HoleSettings s;
  s.max_gap = 0;
  EXPECT_THROW(fillHoles(a, s), std::invalid_argument);
}
