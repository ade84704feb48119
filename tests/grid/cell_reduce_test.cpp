#include "climbcover/grid/cell_reduce.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "climbcover/core/error.hpp"

using namespace climbcover;

namespace {

SurfaceSample s(float rho, LabelId l, Eigen::Vector3f n = Eigen::Vector3f::Zero()) { return {rho, l, n}; }

CellValue reduce(const std::vector<SurfaceSample>& v, ReduceRule rule = {}) {
  return reduceCell(v.data(), v.data() + v.size(), LabelTable::paper(), rule);
}

}  // namespace

TEST(ReduceCell, LargestRadiusGivesRLAndN) {
  const std::vector<SurfaceSample> v = {s(2.0f, label::kFuselage, {1, 0, 0}), s(2.5f, label::kWindow, {0, 1, 0}),
                                        s(2.2f, label::kFuselage, {0, 0, 1}), s(2.4f, label::kFuselage)};
  const CellValue c = reduce(v);
  ASSERT_TRUE(c.valid());
  EXPECT_EQ(c.label, label::kWindow);  // one sample against three: radius decides, not votes
  EXPECT_EQ(c.rho, 2.5f);
  EXPECT_EQ(c.normal, Eigen::Vector3f(0, 1, 0));
}

TEST(ReduceCell, TieInRadiusGoesToTheMajorityLabelOfTheCell) {
  // Window and fuselage share the largest radius; the cell holds more
  // fuselage samples (at smaller radii), so fuselage wins.
  std::vector<SurfaceSample> v = {s(3.0f, label::kWindow, {0, 1, 0}), s(3.0f, label::kFuselage, {1, 0, 0}),
                                  s(2.9f, label::kFuselage), s(2.8f, label::kFuselage)};
  CellValue c = reduce(v);
  EXPECT_EQ(c.label, label::kFuselage);
  EXPECT_EQ(c.normal, Eigen::Vector3f(1, 0, 0));  // the winning label's own sample gives N
  // The other way round once windows are the majority.
  v = {s(3.0f, label::kWindow, {0, 1, 0}), s(3.0f, label::kFuselage), s(2.9f, label::kWindow), s(2.8f, label::kWindow)};
  c = reduce(v);
  EXPECT_EQ(c.label, label::kWindow);
  EXPECT_EQ(c.normal, Eigen::Vector3f(0, 1, 0));
}

TEST(ReduceCell, SamplesTiedForRGiveTheirMeanNormal) {
  // Points of one smooth surface whose radii differ by float noise: which one
  // is the largest must not decide N.
  const std::vector<SurfaceSample> v = {s(3.0f, label::kFuselage, {1, 0, 0}), s(3.0f - 2e-7f, label::kFuselage, {0, 1, 0}),
                                        s(2.5f, label::kFuselage, {0, 0, 1})};
  const CellValue c = reduce(v);
  EXPECT_NEAR((c.normal - Eigen::Vector3f(1, 1, 0).normalized()).norm(), 0, 1e-6);
  EXPECT_EQ(c.rho, 3.0f);
}

TEST(ReduceCell, VoteOnlyAmongTiedLabels) {
  // Hatch is the most frequent label but not at the top: it cannot win.
  const std::vector<SurfaceSample> v = {s(3.0f, label::kWindow), s(3.0f, label::kFuselage), s(3.0f, label::kFuselage),
                                        s(1.0f, label::kHatch), s(1.0f, label::kHatch), s(1.0f, label::kHatch)};
  EXPECT_EQ(reduce(v).label, label::kFuselage);
}

TEST(ReduceCell, EqualVotesGoToTheSmallerIdWhateverTheOrder) {
  std::vector<SurfaceSample> v = {s(3.0f, label::kWindow), s(3.0f, label::kFuselage)};
  EXPECT_EQ(reduce(v).label, label::kFuselage);
  std::swap(v[0], v[1]);
  EXPECT_EQ(reduce(v).label, label::kFuselage);
}

TEST(ReduceCell, TieToleranceIsTheBandBelowTheMaximum) {
  const std::vector<SurfaceSample> v = {s(3.0f, label::kWindow), s(3.0f - 5e-6f, label::kFuselage),
                                        s(2.0f, label::kFuselage)};
  EXPECT_EQ(reduce(v).label, label::kFuselage);  // within 10 um: a tie, fuselage has the votes
  ReduceRule strict;
  strict.tie_tol = 0;
  EXPECT_EQ(reduce(v, strict).label, label::kWindow);
  const std::vector<SurfaceSample> w = {s(3.0f, label::kWindow), s(3.0f - 5e-5f, label::kFuselage),
                                        s(2.0f, label::kFuselage)};
  EXPECT_EQ(reduce(w).label, label::kWindow);  // 50 um below: not a tie
}

TEST(ReduceCell, ObstacleTieBreakPrefersNonTraversable) {
  const std::vector<SurfaceSample> v = {s(3.0f, label::kHatch), s(3.0f, label::kFuselage), s(2.0f, label::kFuselage)};
  EXPECT_EQ(reduce(v).label, label::kFuselage);
  ReduceRule rule;
  rule.tie_break = TieBreak::kObstacle;
  EXPECT_EQ(reduce(v, rule).label, label::kHatch);
}

TEST(ReduceCell, EmptyLabelsAndNonFiniteRadiiAreNoSurface) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  EXPECT_FALSE(reduce({}).valid());
  EXPECT_TRUE(std::isnan(reduce({}).rho));
  EXPECT_FALSE(reduce({s(4.0f, label::kEmpty), s(nan, label::kFuselage)}).valid());
  const CellValue c = reduce({s(nan, label::kWindow), s(9.0f, label::kEmpty), s(2.0f, label::kFuselage)});
  EXPECT_EQ(c.label, label::kFuselage);
  EXPECT_EQ(c.rho, 2.0f);
}

TEST(ReduceCell, RolesFollowTheAttachedFlag) {
  LabelTable t = LabelTable::paper();
  t.add({9, "pylon", {10, 20, 30}, false, true}, "test");
  const RoleTable r = sampleRoles(t);
  EXPECT_EQ(r[label::kEmpty], SampleRole::kIgnored);
  for (LabelId l : {label::kNose, label::kFuselage, label::kWindow, label::kHatch}) EXPECT_EQ(r[l], SampleRole::kSkin);
  for (LabelId l : {label::kEngine, label::kRearStabilizer, label::kWing, label::kWinglet, LabelId(9)})
    EXPECT_EQ(r[l], SampleRole::kAttached);
  EXPECT_EQ(r[10], SampleRole::kUnknown);
}

TEST(ReduceCell, TieBreakNames) {
  EXPECT_EQ(parseTieBreak("majority"), TieBreak::kMajority);
  EXPECT_EQ(parseTieBreak("Obstacle"), TieBreak::kObstacle);
  EXPECT_EQ(tieBreakName(TieBreak::kObstacle), "obstacle");
  try {
    parseTieBreak("first");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--tie-break"), std::string::npos);
  }
}
