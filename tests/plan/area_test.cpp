#include "climbcover/plan/area.hpp"

#include <gtest/gtest.h>

#include "climbcover/plan/traversability.hpp"
#include "test_grids.hpp"

using namespace climbcover;
using namespace climbcover::testing;

namespace {

// A layout in the spirit of the paper's Figure 5 (delta_j = 1, so every
// column is sampled). Obstacle 1 splits the columns 1..8 into an upper and a
// lower strip; obstacle 2 interrupts the upper strip at columns 4..5, so the
// upper strip between the edge and obstacle 1 is two areas told apart by
// cpt, and so are the fully free columns 0 and 9.
const std::vector<std::string> kFigure5 = {
    "..........",  //
    "....22....",  //
    "..........",  //
    ".11111111.",  //
    ".11111111.",  //
    "..........",  //
    "..........",  //
    ".........."};

std::vector<int> segmentsAt(const std::vector<InspectionSegment>& s, int j, int i) {
  for (std::size_t k = 0; k < s.size(); ++k)
    if (s[k].contains({i, j})) return {int(k)};
  return {};
}

}  // namespace

TEST(Area, ObstaclePairReadsOBesideTheSegment) {
  const Traversability t = fromPicture(kFigure5, 1);
  EXPECT_EQ(obstaclePair({0, 0, 7, false, false}, t), std::make_pair(-1, -1));
  EXPECT_EQ(obstaclePair({2, 0, 2, false, false}, t), std::make_pair(-1, 1));
  EXPECT_EQ(obstaclePair({2, 5, 7, false, false}, t), std::make_pair(1, -1));
  EXPECT_EQ(obstaclePair({4, 2, 2, false, false}, t), std::make_pair(2, 1));
  // Direction does not matter: the pair is read in ascending i.
  EXPECT_EQ(obstaclePair({4, 2, 2, true, false}, t), std::make_pair(2, 1));
}

TEST(Area, Figure5LayoutGivesTheExpectedAreas) {
  const Traversability t = fromPicture(kFigure5, 1);
  const auto s = sampleSegments(t);
  ASSERT_EQ(s.size(), 20u);
  const AreaDecomposition d = decomposeAreas(s, t);

  const auto seg = [&](int j, int i) { return segmentsAt(s, j, i).at(0); };
  struct Expected {
    AreaId id;
    std::vector<int> segments;
  };
  const std::vector<Expected> expected = {
      {{-1, -1, 0}, {seg(0, 0)}},
      {{-1, 1, 0}, {seg(1, 0), seg(2, 0), seg(3, 0)}},
      {{1, -1, 0}, {seg(1, 7), seg(2, 7), seg(3, 7), seg(4, 7), seg(5, 7), seg(6, 7), seg(7, 7), seg(8, 7)}},
      {{-1, 2, 0}, {seg(4, 0), seg(5, 0)}},
      {{2, 1, 0}, {seg(4, 2), seg(5, 2)}},
      {{-1, 1, 1}, {seg(6, 0), seg(7, 0), seg(8, 0)}},  // same pair as area 1, not next to it in j
      {{-1, -1, 1}, {seg(9, 0)}},                       // same pair as area 0
  };
  ASSERT_EQ(d.areas.size(), expected.size());
  for (std::size_t m = 0; m < expected.size(); ++m) {
    EXPECT_EQ(d.areas[m].id, expected[m].id) << "area " << m;
    EXPECT_EQ(d.areas[m].segments, expected[m].segments) << "area " << m;
    for (int k : d.areas[m].segments) EXPECT_EQ(d.area_of[std::size_t(k)], int(m));
  }
  // The travel order is the areas one after the other.
  std::vector<int> order;
  for (const auto& e : expected) order.insert(order.end(), e.segments.begin(), e.segments.end());
  EXPECT_EQ(d.order(), order);
}

TEST(Area, ReversalAlternatesWithinAnArea) {
  const Traversability t = fromPicture(kFigure5, 1);
  const auto s = sampleSegments(t);
  const AreaDecomposition d = decomposeAreas(s, t);
  int checked = 0;
  for (const Area& a : d.areas) {
    if (s[std::size_t(a.segments.front())].cells() < 2) continue;  // a single cell has no direction
    ++checked;
    for (std::size_t n = 0; n < a.segments.size(); ++n)
      EXPECT_EQ(d.reversed[std::size_t(a.segments[n])], n % 2) << "area cpt " << a.id.cpt << " segment " << n;
  }
  EXPECT_EQ(checked, 5);
  // Single-cell segments (area (-1, 2)) are never reversed: both ends tie.
  EXPECT_EQ(d.reversed[std::size_t(segmentsAt(s, 5, 0).at(0))], 0);
}

TEST(Area, OnlyASegmentExactlyDeltaJBehindIsJoined) {
  // delta_j = 2: columns 0, 2, 4 on the lattice and an extra segment at 3
  // would not chain with them. Built by hand on a free 6 x 7 grid.
  const Traversability t = fromPicture({".......", ".......", ".......", ".......", ".......", "......."}, 2);
  const std::vector<InspectionSegment> s = {{0, 0, 5, false, false},
                                            {2, 0, 5, false, false},
                                            {3, 0, 5, false, true},
                                            {4, 0, 5, false, false},
                                            {6, 0, 5, false, false}};
  const AreaDecomposition d = decomposeAreas(s, t);
  ASSERT_EQ(d.areas.size(), 2u);
  EXPECT_EQ(d.areas[0].segments, (std::vector<int>{0, 1, 3, 4}));
  EXPECT_EQ(d.areas[1].segments, (std::vector<int>{2}));
  EXPECT_EQ(d.areas[1].id, (AreaId{-1, -1, 1}));
  EXPECT_EQ(d.reversed, (std::vector<std::uint8_t>{0, 1, 0, 0, 1}));
}

TEST(Area, TwoRunsWithTheSamePairInOneColumnKeepTheirOwnAreas) {
  // Hand-made O where obstacles 1 and 2 interleave twice along i, so each
  // column holds two segments between 1 and 2: the first joins cpt 0, the
  // second cpt 1, column after column.
  const Traversability t = fromPicture({"1111", "....", "2222", "1111", "....", "2222"}, 1);
  const auto s = sampleSegments(t);
  ASSERT_EQ(s.size(), 8u);
  const AreaDecomposition d = decomposeAreas(s, t);
  ASSERT_EQ(d.areas.size(), 2u);
  EXPECT_EQ(d.areas[0].id, (AreaId{1, 2, 0}));
  EXPECT_EQ(d.areas[1].id, (AreaId{1, 2, 1}));
  EXPECT_EQ(d.areas[0].segments, (std::vector<int>{0, 2, 4, 6}));
  EXPECT_EQ(d.areas[1].segments, (std::vector<int>{1, 3, 5, 7}));
}

TEST(Area, SegmentsOutOfOrderAreRejected) {
  const Traversability t = fromPicture({"...", "..."}, 1);
  EXPECT_THROW(decomposeAreas({{2, 0, 1, false, false}, {0, 0, 1, false, false}}, t), std::invalid_argument);
}
