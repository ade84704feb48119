#include "climbcover/plan/inspection_segment.hpp"

#include <gtest/gtest.h>

#include "climbcover/plan/traversability.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// Definition 3.7 and the sampling order, checked on any grid.
void expectWellFormed(const Traversability& t, const std::vector<InspectionSegment>& s) {
  const GridGeometry& g = t.geometry;
  std::vector<int> owner(g.cells(), -1);
  for (std::size_t k = 0; k < s.size(); ++k) {
    const InspectionSegment& p = s[k];
    ASSERT_TRUE(p.i_first >= 0 && p.i_first <= p.i_last && p.i_last < g.i_max && p.j >= 0 && p.j < g.j_max);
    EXPECT_FALSE(p.reversed);
    EXPECT_EQ(p.extra, p.j % t.delta_j != 0);
    for (int i = p.i_first; i <= p.i_last; ++i) {
      EXPECT_TRUE(t.isFree(i, p.j));
      EXPECT_EQ(owner[g.index(i, p.j)], -1) << "segments overlap";
      owner[g.index(i, p.j)] = int(k);
    }
    // Maximal: bounded by a non-free cell or the grid's edge row.
    if (p.i_first > 0) {
      EXPECT_FALSE(t.isFree(p.i_first - 1, p.j));
    }
    if (p.i_last < g.i_max - 1) {
      EXPECT_FALSE(t.isFree(p.i_last + 1, p.j));
    }
    if (k > 0) {
      const InspectionSegment& q = s[k - 1];
      EXPECT_TRUE(q.j < p.j || (q.j == p.j && q.i_last < p.i_first)) << "not in sampling order at " << k;
    }
  }
  // Every free cell of a lattice column is in a segment.
  for (int j = 0; j < g.j_max; j += t.delta_j)
    for (int i = 0; i < g.i_max; ++i)
      if (t.isFree(i, j)) {
        EXPECT_GE(owner[g.index(i, j)], 0) << i << "," << j;
      }
}

// The coverage guarantee: each free cell has an inspection cell in its row
// within delta_j columns with only free cells in between (so in its own region).
std::size_t uncoveredCells(const Traversability& t, const std::vector<InspectionSegment>& s) {
  const GridGeometry& g = t.geometry;
  std::vector<std::uint8_t> inspected(g.cells(), 0);
  for (const auto& p : s)
    for (int i = p.i_first; i <= p.i_last; ++i) inspected[g.index(i, p.j)] = 1;
  std::size_t uncovered = 0;
  for (int i = 0; i < g.i_max; ++i)
    for (int c = 0; c < g.j_max; ++c) {
      if (!t.isFree(i, c)) continue;
      bool covered = false;
      for (int dir : {-1, 1})
        for (int j = c, n = 0; n <= t.delta_j && j >= 0 && j < g.j_max && t.isFree(i, j); j += dir, ++n)
          covered = covered || inspected[g.index(i, j)];
      uncovered += !covered;
    }
  return uncovered;
}

}  // namespace

TEST(InspectionSegment, TravelOrderFollowsDirection) {
  InspectionSegment p{7, 3, 6, false, false};
  EXPECT_EQ(p.cells(), 4);
  EXPECT_EQ(p.begin(), (CellIndex{3, 7}));
  EXPECT_EQ(p.end(), (CellIndex{6, 7}));
  EXPECT_EQ(p.at(1), (CellIndex{4, 7}));
  p.reversed = true;
  EXPECT_EQ(p.begin(), (CellIndex{6, 7}));
  EXPECT_EQ(p.end(), (CellIndex{3, 7}));
  EXPECT_EQ(p.at(1), (CellIndex{5, 7}));
  EXPECT_TRUE(p.contains({4, 7}));
  EXPECT_FALSE(p.contains({4, 8}));
}

TEST(SampleSegments, OpenCylinderGivesFullColumnsOnTheLattice) {
  const Traversability t = computeTraversability(cylinder(30, 23), 3);
  const auto s = sampleSegments(t);
  ASSERT_EQ(s.size(), 8u);  // columns 0, 3, ..., 21
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_EQ(s[k].j, int(3 * k));
    EXPECT_EQ(s[k].i_first, 0);
    EXPECT_EQ(s[k].i_last, 29);  // up to the seam, never across it
  }
  EXPECT_EQ(uncoveredCells(t, s), 0u);
}

TEST(SampleSegments, OrphanRunsGetOneExtraSegmentThroughTheirMiddle) {
  // delta_j = 4: lattice columns 0, 4, 8. Rows 1..3 hold free runs between
  // columns 4 and 8 that no lattice segment reaches; row 6 holds one after
  // the last lattice column, at the grid's end.
  const Traversability t = fromPicture({"111111111111",
                                        "11111...1111",
                                        "11111...1111",
                                        "111111.11111",
                                        "111111111111",
                                        "............",
                                        "111111111...",
                                        "111111111111"},
                                       4);
  const auto s = sampleSegments(t);
  expectWellFormed(t, s);
  const std::vector<InspectionSegment> expected = {
      {0, 5, 5, false, false}, {4, 5, 5, false, false}, {6, 1, 3, false, true},
      {8, 5, 5, false, false}, {10, 5, 6, false, true}};
  EXPECT_EQ(s, expected);
  EXPECT_EQ(uncoveredCells(t, s), 0u);
}

TEST(SampleSegments, EveryFreeCellIsCoveredOnRandomGrids) {
  std::size_t extras = 0;
  for (unsigned seed = 1; seed <= 40; ++seed) {
    const int i_max = 20 + int(seed * 7 % 60), j_max = 25 + int(seed * 13 % 90);
    const GridAssets a = randomAssets(seed, i_max, j_max, 4 + int(seed % 12));
    for (int dj : {1, 2, 3, 5}) {
      if (2 * dj + 1 > j_max) continue;
      const Traversability t = computeTraversability(a, dj);
      const auto s = sampleSegments(t);
      expectWellFormed(t, s);
      EXPECT_EQ(uncoveredCells(t, s), 0u) << "seed " << seed << " delta_j " << dj;
      for (const auto& p : s) extras += p.extra;
    }
  }
  EXPECT_GT(extras, 0u) << "the random grids should exercise the extra segments";
}

TEST(SampleSegments, SpeckledGridsAreCoveredToo) {
  // Without dilation (radius 0) the free space is ragged noise: the worst
  // case for the orphan rule.
  for (unsigned seed = 7; seed < 17; ++seed) {
    const GridGeometry g = makeGeometry(31, 47);
    Traversability t = computeTraversability(g, randomMask(seed, g, 0.3), 0);
    t.delta_j = 2 + int(seed % 4);
    const auto s = sampleSegments(t);
    expectWellFormed(t, s);
    EXPECT_EQ(uncoveredCells(t, s), 0u) << seed;
  }
}
