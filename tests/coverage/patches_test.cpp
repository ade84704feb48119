#include "climbcover/coverage/patches.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "climbcover/coverage/summary.hpp"
#include "coverage_test_util.hpp"

namespace climbcover::coverage {
namespace {
using testing::Hatch;
using testing::poseAt;
using testing::revolution;

// A full turn round a cylinder (R = 1, z in [0, 3]) at z = 1.2 with a 0.8 m
// line leaves two rings unscanned: z in [0, 0.8] and [1.6, 3].
std::vector<SensorPose> ring(const GridAssets& a, double z) {
  const auto r = [](double) { return 1.0; };
  std::vector<SensorPose> poses;
  for (int k = 0; k <= 130; ++k) poses.push_back(poseAt(a, r, -M_PI + 2 * M_PI * k / 130, z, 1, 0, k < 130));
  return poses;
}

TEST(UnscannedPatches, TwoRingsLargestFirstAcrossTheSeam) {
  const GridAssets a = revolution(120, 20, 0.15, [](double) { return 1.0; });
  const SkinSamples skin = skinFromGrid(a, {0.02, 1});
  SweepSettings st;
  st.sensor_width = 0.8;
  const SweepResult r = countPasses(skin, ring(a, 1.2), st);
  const std::vector<UnscannedPatch> p = unscannedPatches(skin, r.passes, a);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_NEAR(p[0].area_m2, 2 * M_PI * 1.4, 0.005 * 2 * M_PI * 1.4);
  EXPECT_NEAR(p[1].area_m2, 2 * M_PI * 0.8, 0.005 * 2 * M_PI * 0.8);
  EXPECT_NEAR(p[0].axial, 2.3, 0.01);
  EXPECT_NEAR(p[1].axial, 0.4, 0.01);
  // A whole ring's 3D centroid is on the axis.
  EXPECT_NEAR(p[0].position.head<2>().norm(), 0, 0.01);
  EXPECT_EQ(p[0].nearest_obstacle, label::kEmpty);  // no obstacle anywhere
  double total = 0;
  for (const auto& q : p) total += q.area_m2;
  EXPECT_NEAR(total, summarize(skin, r.passes).area_by_passes[0], 1e-6 * total);
}

TEST(UnscannedPatches, NearestObstacleIsTheHatchBesideThePatch) {
  const Hatch h{-0.3, 0.3, 2.1, 2.7};
  const GridAssets a = revolution(120, 20, 0.15, [](double) { return 1.0; }, &h);
  const SkinSamples skin = skinFromGrid(a, {0.02, 1});
  SweepSettings st;
  st.sensor_width = 0.8;
  const SweepResult r = countPasses(skin, ring(a, 1.2), st);
  const std::vector<UnscannedPatch> p = unscannedPatches(skin, r.passes, a);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].nearest_obstacle, label::kHatch);
  EXPECT_LT(p[0].obstacle_distance_m, 0.2);
  EXPECT_EQ(p[1].nearest_obstacle, label::kHatch);
  // From the cell holding z = 0.8 (centre 0.825) to the hatch's first (2.175), centre to centre.
  EXPECT_NEAR(p[1].obstacle_distance_m, 2.175 - 0.825, 1e-9);
}

TEST(UnscannedPatches, SeparatePatchesStaySeparate) {
  // Two short arcs on opposite sides leave one big patch; nothing scanned
  // leaves one patch of the whole skin.
  const GridAssets a = revolution(60, 10, 0.3, [](double) { return 1.0; });
  const SkinSamples skin = skinFromGrid(a, {0.05, 1});
  const std::vector<std::uint16_t> none(skin.size(), 0);
  const std::vector<UnscannedPatch> all = unscannedPatches(skin, none, a);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_NEAR(all[0].area_m2, skin.area(), 1e-6 * skin.area());
  // Mark a full ring of cells scanned: two patches remain.
  std::vector<std::uint16_t> band(skin.size(), 0);
  for (std::size_t n = 0; n < skin.size(); ++n) band[n] = std::abs(skin.samples[n].axial - 1.5) < 0.2;
  EXPECT_EQ(unscannedPatches(skin, band, a).size(), 2u);
}

}  // namespace
}  // namespace climbcover::coverage
