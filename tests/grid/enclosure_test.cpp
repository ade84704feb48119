#include "climbcover/grid/enclosure.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

using namespace climbcover;

namespace {

// A grid drawn as text, one string per row (theta), one character per column:
// '.' fuselage, 'W' wing, 'F' rear stabilizer, 'H' hatch, ' ' empty.
GridAssets draw(const std::vector<std::string>& rows) {
  const GridGeometry g = GridGeometry::ring(int(rows.size()), int(rows[0].size()), 0.24);
  GridAssets a;
  a.resize(g);
  for (int i = 0; i < g.i_max; ++i)
    for (int j = 0; j < g.j_max; ++j) {
      const char ch = rows[std::size_t(i)][std::size_t(j)];
      const LabelId l = ch == '.'   ? label::kFuselage
                        : ch == 'W' ? label::kWing
                        : ch == 'F' ? label::kRearStabilizer
                        : ch == 'H' ? label::kHatch
                                    : label::kEmpty;
      a.label[g.index(i, j)] = l;
      if (l != label::kEmpty) a.radius[g.index(i, j)] = 3.0f;
    }
  return a;
}

std::vector<std::string> text(const GridAssets& a) {
  std::vector<std::string> rows;
  for (int i = 0; i < a.geometry.i_max; ++i) {
    std::string r;
    for (int j = 0; j < a.geometry.j_max; ++j) {
      const LabelId l = a.label[a.geometry.index(i, j)];
      r += l == label::kFuselage ? '.' : l == label::kWing ? 'W' : l == label::kRearStabilizer ? 'F' : l == label::kHatch ? 'H' : ' ';
    }
    rows.push_back(r);
  }
  return rows;
}

}  // namespace

TEST(FillEnclosed, SkinInsideAWingRootOutlineBecomesWing) {
  GridAssets a = draw({
      "..........",
      "..WWWWW...",
      "..W...W...",
      "..W. .W...",  // an empty cell inside too: no skin under the root
      "..WWWWW...",
      "..........",
  });
  const EnclosureReport r = fillEnclosed(a);
  EXPECT_EQ(r.cells_filled, 6u);
  EXPECT_EQ(text(a), (std::vector<std::string>{
                         "..........",
                         "..WWWWW...",
                         "..WWWWW...",
                         "..WWWWW...",
                         "..WWWWW...",
                         "..........",
                     }));
  // Skin radius is kept, the empty cell stays without surface for fillHoles.
  EXPECT_EQ(a.radius[a.geometry.index(2, 3)], 3.0f);
  EXPECT_TRUE(std::isnan(a.radius[a.geometry.index(3, 4)]));
}

TEST(FillEnclosed, OutlineAcrossTheSeamIsClosed) {
  // Rows 0 and 5 touch: the outline runs over the seam.
  GridAssets a = draw({
      "..W..W....",
      "..WWWW....",
      "..........",
      "..........",
      "..WWWW....",
      "..W..W....",
  });
  EXPECT_EQ(fillEnclosed(a).cells_filled, 4u);
  EXPECT_EQ(text(a)[0], "..WWWW....");
  EXPECT_EQ(text(a)[5], "..WWWW....");
  EXPECT_EQ(text(a)[2], "..........");
}

TEST(FillEnclosed, DiagonalOutlineDoesNotLeak) {
  // An 8-connected diamond: the 4-connected complement cannot slip through
  // its diagonal steps.
  GridAssets a = draw({
      "..........",
      "....W.....",
      "...W.W....",
      "..W...W...",
      "...W.W....",
      "....W.....",
      "..........",
  });
  EXPECT_EQ(fillEnclosed(a).cells_filled, 5u);
  EXPECT_EQ(text(a)[3], "..WWWWW...");
}

TEST(FillEnclosed, OpenOutlinesAndAxialEndsAreNotFilled) {
  // A gap in the outline, and a U open onto the grid's first column.
  GridAssets a = draw({
      "..........",
      "WWW..WWWW.",
      "..W..W..W.",
      "WWW..W..W.",
      ".....WW.W.",
      "..........",
  });
  const std::vector<std::string> before = text(a);
  EXPECT_EQ(fillEnclosed(a).cells_filled, 0u);
  EXPECT_EQ(text(a), before);
}

TEST(FillEnclosed, OnlyAttachedLabelsEncloseAndEachOnItsOwn) {
  GridAssets a = draw({
      "..........",
      ".HHH.FFF..",
      ".H.H.F.F..",
      ".HHH.FFF..",
      "..........",
      "..........",
  });
  EXPECT_EQ(fillEnclosed(a).cells_filled, 1u);
  EXPECT_EQ(text(a)[2], ".H.H.FFF..");  // a hatch is skin: it encloses nothing
}

TEST(FillEnclosed, NestedOutlinesTakeTheOuterPart) {
  // A fin outline inside a wing outline, then the other way round: the outer
  // part covers the inner one whichever has the smaller id.
  GridAssets a = draw({
      "..........",
      ".WWWWWWW..",
      ".W.FFF.W..",
      ".W.F.F.W..",
      ".W.FFF.W..",
      ".WWWWWWW..",
      "..........",
  });
  EXPECT_EQ(fillEnclosed(a).cells_filled, 1u + 15u);  // the fin fills its centre, then the wing its interior
  for (int i = 1; i <= 5; ++i) EXPECT_EQ(text(a)[std::size_t(i)], ".WWWWWWW..") << i;
  GridAssets b = draw({
      "..........",
      ".FFFFFFF..",
      ".F.WWW.F..",
      ".F.W.W.F..",
      ".F.WWW.F..",
      ".FFFFFFF..",
      "..........",
  });
  fillEnclosed(b);
  for (int i = 1; i <= 5; ++i) EXPECT_EQ(text(b)[std::size_t(i)], ".FFFFFFF..") << i;
}

TEST(FillEnclosed, ClosingBridgesAScansGappedOutlineAndOnlyWhenAsked) {
  // A root outline with a two-cell gap (a scan's thin trailing edge). Rows
  // of skin around it: theta is periodic, the closing works across the seam.
  const std::string sky = "............";
  const std::vector<std::string> gapped = {
      sky, sky, "..WWW..WW...", "..W......W..", "..W......W..", "..WWWWWWWW..", sky, sky,
  };
  GridAssets open = draw(gapped);
  EXPECT_EQ(fillEnclosed(open).cells_filled, 0u);  // as a mesh: an open outline encloses nothing
  GridAssets closed = draw(gapped);
  const EnclosureReport r = fillEnclosed(closed, 1);
  EXPECT_EQ(text(closed), (std::vector<std::string>{
                              sky, sky, "..WWWWWWW...", "..WWWWWWWW..", "..WWWWWWWW..", "..WWWWWWWW..", sky, sky,
                          }));
  EXPECT_EQ(r.cells_filled, 14u);  // the gap (2) and the inside (12)
  // A closed outline gives the same result with or without closing.
  const std::string s10 = "..........";
  GridAssets ring = draw({s10, s10, "..WWWWW...", "..W...W...", "..WWWWW...", s10, s10});
  GridAssets ring_closed = ring;
  fillEnclosed(ring);
  fillEnclosed(ring_closed, 1);
  EXPECT_EQ(text(ring), text(ring_closed));
}

// The separable closing (rows, then columns) against the square's
// definition, cell by cell: fillEnclosed(g, k) must equal fillEnclosed on
// g with its closing by a (2k+1)^2 square drawn in (closing only adds
// cells, so its cells are the wall either way). Random wing cells, theta
// periodic (the square wraps the seam), the axial ends inside for the
// erosion.
TEST(FillEnclosed, SeparableClosingEqualsTheSquaresDefinition) {
  std::uint32_t seed = 17;
  auto next = [&] { return (seed = seed * 1664525u + 1013904223u) >> 8; };
  for (const int k : {1, 2, 3}) {
    const GridGeometry g = GridGeometry::ring(23, 31, 0.24);
    GridAssets a;
    a.resize(g);
    for (std::size_t c = 0; c < g.cells(); ++c) {
      a.label[c] = next() % 7 == 0 ? label::kWing : label::kFuselage;
      a.radius[c] = 3.0f;
    }
    GridAssets square = a;
    std::vector<std::uint8_t> dilated(g.cells(), 0);
    for (int i = 0; i < g.i_max; ++i)
      for (int j = 0; j < g.j_max; ++j)
        for (int di = -k; di <= k; ++di)
          for (int dj = -k; dj <= k; ++dj) {
            const int jj = j + dj;
            if (jj >= 0 && jj < g.j_max && a.label[g.index(g.wrapRow(i + di), jj)] == label::kWing) dilated[g.index(i, j)] = 1;
          }
    std::size_t added = 0;
    for (int i = 0; i < g.i_max; ++i)
      for (int j = 0; j < g.j_max; ++j) {
        bool all = true;
        for (int di = -k; di <= k; ++di)
          for (int dj = -k; dj <= k; ++dj) {
            const int jj = j + dj;
            all = all && (jj < 0 || jj >= g.j_max || dilated[g.index(g.wrapRow(i + di), jj)]);
          }
        const std::size_t c = g.index(i, j);
        if (all && square.label[c] != label::kWing) square.label[c] = label::kWing, ++added;
      }
    ASSERT_GT(added, 0u) << "the case has gaps to close (k " << k << ")";
    fillEnclosed(a, k);
    fillEnclosed(square, 0);
    EXPECT_EQ(text(a), text(square)) << "k " << k;
  }
}
