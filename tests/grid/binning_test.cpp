#include "climbcover/grid/binning.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace climbcover;

namespace {

// 4 rows of 90 degrees from theta = -pi, 3 columns of 1 m from z = 0.
GridGeometry quarters() {
  GridGeometry g;
  g.i_max = 4;
  g.j_max = 3;
  g.dtheta = M_PI / 2;
  g.dz = 1;
  g.theta_min = -M_PI;
  g.z_min = 0;
  return g;
}

// Axis +z, up +y: ex = +x, theta = atan2(y, x).
const CylFrame kFrame({0, 0, 0}, {0, 0, 1}, {0, 1, 0});

void add(LabelledCloud& c, double rho, double theta, double z, LabelId l) {
  c.points.push_back(kFrame.toCartesian(rho, theta, z).cast<float>());
  c.labels.push_back(l);
}

std::size_t count(const PackedSamples& p, std::size_t cell) { return p.offsets()[cell + 1] - p.offsets()[cell]; }

}  // namespace

TEST(BinCloud, PointsLandInTheirCellInCloudOrder) {
  const GridGeometry g = quarters();
  LabelledCloud c;
  add(c, 2.0, 0.3, 1.5, label::kFuselage);   // row 2 (theta in [0, pi/2)), column 1
  add(c, 3.0, -2.0, 0.2, label::kWindow);    // row 0, column 0
  add(c, 2.5, 0.4, 1.7, label::kHatch);      // row 2, column 1 again
  add(c, 1.0, 3.0, 2.9, label::kFuselage);   // row 3, column 2
  add(c, 1.0, 3.0, 3.5, label::kFuselage);   // beyond z_hi: outside
  add(c, 1.0, 3.0, -0.1, label::kFuselage);  // before z_lo: outside
  const BinnedCloud bc = binCloud(c, kFrame, g, 0.0, 3.0);
  const PackedSamples& b = bc.samples;
  EXPECT_EQ(b.cells(), 12u);
  EXPECT_EQ(bc.points_outside, 2u);
  std::vector<SurfaceSample> out;
  b.gather(g.index(2, 1), out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].label, label::kFuselage);  // stable: cloud order kept
  EXPECT_EQ(out[1].label, label::kHatch);
  EXPECT_NEAR(out[0].rho, 2.0f, 1e-6);
  EXPECT_NEAR(out[1].rho, 2.5f, 1e-6);
  EXPECT_EQ(out[0].normal, Eigen::Vector3f::Zero());  // the cloud has no normals
  b.gather(g.index(0, 0), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, label::kWindow);
  EXPECT_EQ(count(b, g.index(3, 2)), 1u);
  std::size_t total = 0;
  for (std::size_t k = 0; k < g.cells(); ++k) total += count(b, k);
  EXPECT_EQ(total, 4u);
}

TEST(BinCloud, FarEndOfTheRangeGoesToTheLastColumn) {
  GridGeometry g = quarters();
  LabelledCloud c;
  add(c, 2.0, 0.3, 3.0, label::kFuselage);  // z = z_min + j_max dz: the grid's far edge
  const BinnedCloud bc = binCloud(c, kFrame, g, 0.0, 3.0);
  const PackedSamples& b = bc.samples;
  EXPECT_EQ(bc.points_outside, 0u);
  EXPECT_EQ(count(b, g.index(2, 2)), 1u);
}

TEST(BinCloud, SeamSidesAndNormals) {
  const GridGeometry g = quarters();
  LabelledCloud c;
  add(c, 2.0, M_PI - 1e-4, 0.5, label::kFuselage);   // just below +pi: last row
  add(c, 2.0, -M_PI + 1e-4, 0.5, label::kFuselage);  // just above -pi: first row
  c.normals = {Eigen::Vector3f(-1, 0, 0), Eigen::Vector3f(0, 0, 1)};
  const BinnedCloud bc = binCloud(c, kFrame, g, 0.0, 3.0);
  const PackedSamples& b = bc.samples;
  std::vector<SurfaceSample> out;
  b.gather(g.index(3, 0), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].normal, Eigen::Vector3f(-1, 0, 0));
  b.gather(g.index(0, 0), out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].normal, Eigen::Vector3f(0, 0, 1));
}

TEST(BinCloud, APointOnACellBorderIsASampleOfEveryCellItTouches) {
  const GridGeometry g = quarters();
  LabelledCloud c;
  add(c, 2.0, 0.0, 0.5, label::kFuselage);             // the border of rows 1 and 2
  add(c, 2.0, 0.3, 1.0, label::kWindow);               // the border of columns 0 and 1
  add(c, 2.0, M_PI / 2, 2.0, label::kHatch);           // a corner: rows 2, 3 x columns 1, 2
  add(c, 2.0, 0.3, 0.5, label::kNose);                 // inside row 2, column 0: there only
  add(c, 2.0, 2e-6, 0.6, label::kEngine);              // 2 micrometres above the rows' border: both
  add(c, 2.0, 1e-4, 0.7, label::kWing);                // 0.2 mm above it: row 2 only
  add(c, 2.0, -M_PI, 0.5, label::kFuselage);           // on the seam: rows 0 and 3
  add(c, 2.0, 0.3, 0.0, label::kFuselage);             // the grid's start: no column before it
  const BinnedCloud bc = binCloud(c, kFrame, g, 0.0, 3.0);
  const PackedSamples& b = bc.samples;
  std::vector<SurfaceSample> out;
  auto labels = [&](int i, int j) {
    b.gather(g.index(i, j), out);
    std::vector<int> l;
    for (const auto& s : out) l.push_back(s.label);
    return l;
  };
  using V = std::vector<int>;
  EXPECT_EQ(labels(1, 0), (V{label::kFuselage, label::kEngine}));
  EXPECT_EQ(labels(2, 0), (V{label::kFuselage, label::kWindow, label::kNose, label::kEngine, label::kWing,
                             label::kFuselage}));
  EXPECT_EQ(labels(2, 1), (V{label::kWindow, label::kHatch}));
  EXPECT_EQ(labels(3, 1), (V{label::kHatch}));
  EXPECT_EQ(labels(3, 2), (V{label::kHatch}));
  EXPECT_EQ(labels(2, 2), (V{label::kHatch}));
  EXPECT_EQ(labels(0, 0), (V{label::kFuselage}));
  EXPECT_EQ(labels(3, 0), (V{label::kFuselage}));
  std::size_t total = 0;
  for (std::size_t k = 0; k < g.cells(); ++k) total += count(b, k);
  EXPECT_EQ(total, 2u + 2u + 4u + 1u + 2u + 1u + 2u + 1u);
}

TEST(BinCloud, RoundingNoiseAtABorderDoesNotChangeTheCellsLargestRadius) {
  // A line of outermost points (a facet edge) exactly on the border of rows
  // 1 and 2, and lower points inside both rows. Jittered by float-sized
  // noise, the line still reaches both rows.
  const GridGeometry g = quarters();
  for (double jitter : {0.0, 1e-6, -1e-6, 3e-6}) {
    LabelledCloud c;
    for (int k = 0; k < 20; ++k) {
      const double noise = (k % 2 ? jitter : -jitter) / 2.0;
      add(c, 2.0, noise, 0.05 + 0.045 * k, label::kFuselage);
      add(c, 1.99, -0.4, 0.05 + 0.045 * k, label::kFuselage);
      add(c, 1.99, 0.4, 0.05 + 0.045 * k, label::kFuselage);
    }
    const BinnedCloud bc = binCloud(c, kFrame, g, 0.0, 3.0);
    for (int i : {1, 2}) {
      std::vector<SurfaceSample> out;
      bc.samples.gather(g.index(i, 0), out);
      float best = 0;
      for (const auto& s : out) best = std::max(best, s.rho);
      EXPECT_NEAR(best, 2.0f, 1e-6) << "row " << i << " jitter " << jitter;
    }
  }
}
