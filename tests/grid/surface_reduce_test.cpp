#include "climbcover/grid/surface_reduce.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "climbcover/core/error.hpp"

using namespace climbcover;

namespace {

const float kNoRadius = std::numeric_limits<float>::quiet_NaN();

GridGeometry small() {
  return GridGeometry::ring(10, 8, 1.0);
}

// Samples per cell, flattened into a PackedSamples on demand.
struct Cells {
  GridGeometry g = small();
  std::vector<std::vector<SurfaceSample>> at = std::vector<std::vector<SurfaceSample>>(small().cells());

  std::vector<SurfaceSample>& operator()(int i, int j) { return at[g.index(i, j)]; }
  PackedSamples packed() const {
    PackedSamples p(g.cells());
    for (const auto& cell : at) {
      for (const auto& s : cell) p.push(s);
      p.endCell();
    }
    return p;
  }
};

// Every cell one fuselage sample at 3 m with the normal (0, 0, 1).
Cells skin() {
  Cells c;
  for (auto& cell : c.at) cell.push_back({3.0f, label::kFuselage, {0, 0, 1}});
  return c;
}

struct Reduced {
  GridAssets grid;
  SurfaceReport report;
};

Reduced reduce(const Cells& c, double tol = 0.2, LabelTable labels = LabelTable::paper()) {
  Reduced r;
  r.grid.labels = labels;
  r.grid.resize(c.g);
  FootprintSettings s;
  s.attach_tol = tol;
  r.report = reduceSurface(c.packed(), labels, s, r.grid);
  return r;
}

}  // namespace

TEST(ReduceSurface, SkinOnlyIsThePapersRule) {
  Cells c = skin();
  c(1, 1).push_back({3.2f, label::kWindow, {1, 0, 0}});
  c(2, 2).clear();
  const Reduced r = reduce(c);
  EXPECT_EQ(r.grid.label[c.g.index(1, 1)], label::kWindow);
  EXPECT_EQ(r.grid.radius[c.g.index(1, 1)], 3.2f);
  EXPECT_EQ(r.grid.normalAt(1, 1), Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(r.grid.label[c.g.index(2, 2)], label::kEmpty);
  EXPECT_TRUE(std::isnan(r.grid.radius[c.g.index(2, 2)]));
  EXPECT_EQ(r.report.skin_cells, c.g.cells() - 1);
  EXPECT_EQ(r.report.footprint_cells, 0u);
}

TEST(ReduceSurface, AttachedPointNearTheSkinIsAFootprintOnTheSkinRadius) {
  Cells c = skin();
  c(2, 3).push_back({3.15f, label::kWing, {0, 1, 0}});  // 0.15 out: within 0.2
  const Reduced r = reduce(c);
  const std::size_t k = c.g.index(2, 3);
  EXPECT_EQ(r.grid.label[k], label::kWing);                 // the obstacle wins
  EXPECT_EQ(r.grid.radius[k], 3.0f);                        // R stays where the robot would drive
  EXPECT_EQ(r.grid.normalAt(2, 3), Eigen::Vector3d(0, 0, 1));  // with the skin's N
  EXPECT_EQ(r.report.footprint_cells, 1u);
}

TEST(ReduceSurface, FootprintOnlySamplesNeverSetTheSkin) {
  // The exact mode's area samples: points of a part somewhere in the cell.
  Cells c = skin();
  c(3, 3) = {{3.5f, label::kFuselage, {0, 1, 0}, true}};   // skin seen only by area: no surface
  c(4, 4).push_back({3.1f, label::kWindow, {1, 0, 0}, true});  // outermost, but not the centre's
  c(5, 5).push_back({3.05f, label::kWing, {0, 1, 0}, true});   // a wing near the skin: footprint
  c(6, 6).push_back({3.5f, label::kWing, {0, 1, 0}, true});    // far out: dropped
  const Reduced r = reduce(c);
  EXPECT_EQ(r.grid.label[c.g.index(3, 3)], label::kEmpty);
  EXPECT_TRUE(std::isnan(r.grid.radius[c.g.index(3, 3)]));
  EXPECT_EQ(r.grid.label[c.g.index(4, 4)], label::kFuselage);
  EXPECT_EQ(r.grid.radius[c.g.index(4, 4)], 3.0f);
  EXPECT_EQ(r.grid.label[c.g.index(5, 5)], label::kWing);
  EXPECT_EQ(r.grid.radius[c.g.index(5, 5)], 3.0f);
  EXPECT_EQ(r.grid.normalAt(5, 5), Eigen::Vector3d(0, 0, 1));
  EXPECT_EQ(r.grid.label[c.g.index(6, 6)], label::kFuselage);
  EXPECT_EQ(r.report.skin_cells, c.g.cells() - 1);
  EXPECT_EQ(r.report.footprint_cells, 1u);
  EXPECT_EQ(r.report.points_off_skin, 1u);
}

TEST(ReduceSurface, AttachedPointsFarOutAreDroppedDeepInsideIgnored) {
  Cells c = skin();
  c(4, 4).push_back({3.5f, label::kEngine});           // an engine on its pylon
  c(4, 5).push_back({2.5f, label::kWing});             // a wing box through the fuselage
  c(4, 6).push_back({3.0f + 0.25f, label::kWinglet});  // just beyond the tolerance
  const Reduced r = reduce(c);
  for (int j : {4, 5, 6}) {
    EXPECT_EQ(r.grid.label[c.g.index(4, j)], label::kFuselage) << j;
    EXPECT_EQ(r.grid.radius[c.g.index(4, j)], 3.0f);
  }
  EXPECT_EQ(r.report.points_off_skin, 2u);
  EXPECT_EQ(r.report.points_under_skin, 1u);
  EXPECT_EQ(r.report.footprint_cells, 0u);
  // A wider tolerance keeps the winglet point.
  EXPECT_EQ(reduce(c, 0.3).grid.label[c.g.index(4, 6)], label::kWinglet);
}

TEST(ReduceSurface, CellWithoutSkinUsesItsNeighboursSkin) {
  Cells c = skin();
  c(5, 5) = {{3.05f, label::kRearStabilizer, {0, 1, 0}}};  // no skin here
  c(6, 6) = {{3.6f, label::kRearStabilizer}};          // no skin, too far out
  const Reduced r = reduce(c);
  EXPECT_EQ(r.grid.label[c.g.index(5, 5)], label::kRearStabilizer);
  EXPECT_EQ(r.grid.radius[c.g.index(5, 5)], 3.05f);  // no skin: the footprint point itself
  EXPECT_EQ(r.grid.normalAt(5, 5), Eigen::Vector3d(0, 1, 0));
  EXPECT_EQ(r.grid.label[c.g.index(6, 6)], label::kEmpty);
  EXPECT_EQ(r.report.points_off_skin, 1u);
}

TEST(ReduceSurface, NoSkinInReachDropsAttachedPoints) {
  Cells c;
  c(3, 3) = {{3.0f, label::kWing}, {3.1f, label::kWing}};
  const Reduced r = reduce(c);
  EXPECT_EQ(r.report.points_no_skin, 2u);
  EXPECT_EQ(r.grid.label[c.g.index(3, 3)], label::kEmpty);
}

TEST(ReduceSurface, RuleDefinedAttachedLabelsAndTheRuleAmongKeptPoints) {
  LabelTable t = LabelTable::paper();
  t.add({9, "pylon", {12, 34, 56}, false, true}, "test");
  Cells c = skin();
  // Pylon and engine both within the tolerance: the outermost kept point
  // labels the cell; the wing beyond it is dropped first, so cannot win.
  c(7, 1).push_back({3.1f, LabelId(9)});
  c(7, 1).push_back({3.15f, label::kEngine});
  c(7, 1).push_back({3.9f, label::kWing});
  const Reduced r = reduce(c, 0.2, t);
  EXPECT_EQ(r.grid.label[c.g.index(7, 1)], label::kEngine);
  c(7, 1).pop_back();
  c(7, 1).pop_back();
  EXPECT_EQ(reduce(c, 0.2, t).grid.label[c.g.index(7, 1)], LabelId(9));
}

TEST(ReduceSurface, UnknownLabelIsAnInputError) {
  Cells c = skin();
  c(0, 0).push_back({3.0f, LabelId(42)});
  try {
    reduce(c);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("label 42"), std::string::npos) << e.what();
  }
}

TEST(ReduceSurface, GridMustMatchTheSource) {
  GridAssets grid;
  GridGeometry g = small();
  g.j_max = 7;
  grid.resize(g);
  FootprintSettings s;
  s.attach_tol = 0.1;
  EXPECT_THROW(reduceSurface(skin().packed(), LabelTable::paper(), s, grid), std::invalid_argument);
}

TEST(SkinReference, InterpolatesLinearlyAcrossTheSeamAndGivesUp) {
  const GridGeometry g = small();
  std::vector<float> r(g.cells(), kNoRadius);
  // Column 2: row 9 at 3 m, row 1 at 4 m; row 0 between them across the seam.
  r[g.index(9, 2)] = 3.0f;
  r[g.index(1, 2)] = 4.0f;
  EXPECT_NEAR(skinReference(r, g, 0, 2, 3), 3.5f, 1e-6);
  // Distance 1 from 3 m, 2 from 4 m: one third of the way.
  r[g.index(1, 2)] = kNoRadius;
  r[g.index(2, 2)] = 4.0f;
  EXPECT_NEAR(skinReference(r, g, 0, 2, 3), 3.0f + 1.0f / 3.0f, 1e-6);
  EXPECT_NEAR(skinReference(r, g, 0, 2, 1), 3.0f, 1e-6);  // only the near one within reach
  EXPECT_EQ(skinReference(r, g, 9, 2, 3), 3.0f);          // own value
  EXPECT_TRUE(std::isnan(skinReference(r, g, 5, 6, 3)));
  // Along the axis, not periodic: column 0 sees only column 1.
  r.assign(g.cells(), kNoRadius);
  r[g.index(4, 1)] = 2.0f;
  r[g.index(4, 7)] = 9.0f;
  EXPECT_EQ(skinReference(r, g, 4, 0, 3), 2.0f);
}
