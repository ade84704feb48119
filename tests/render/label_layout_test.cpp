#include "climbcover/render/label_layout.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace climbcover::render;

namespace {
const cv::Rect kBounds(0, 0, 200, 100);
const cv::Size kFull(40, 14), kShort(10, 14);
}  // namespace

TEST(LabelLayout, ALabelWithRoomTakesItsFirstCandidate) {
  const auto p = placeLabels({{{kFull}, {{50, 50}, {150, 50}}}}, kBounds);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].box, cv::Rect(30, 43, 40, 14));
  EXPECT_TRUE(p[0].clear);
  EXPECT_EQ(p[0].form, 0u);
}

TEST(LabelLayout, ALaterLabelMovesToItsNextCandidateInsteadOfCoveringAnEarlierOne) {
  const auto p = placeLabels({{{kFull}, {{50, 50}}}, {{kFull}, {{60, 50}, {60, 60}, {60, 70}}}}, kBounds);
  EXPECT_EQ(p[0].box, cv::Rect(30, 43, 40, 14));
  // (60, 60) would still overlap by 4 rows.
  EXPECT_EQ(p[1].box, cv::Rect(40, 63, 40, 14));
  EXPECT_TRUE(p[1].clear);
  EXPECT_FALSE(overlaps(p[0].box, p[1].box));
  EXPECT_FALSE(overlaps(cv::Rect(0, 0, 10, 10), cv::Rect(10, 0, 10, 10)));
  EXPECT_TRUE(overlaps(cv::Rect(0, 0, 10, 10), cv::Rect(9, 9, 10, 10)));
}

TEST(LabelLayout, CandidatesThatWouldLeaveTheBoundsAreSkipped) {
  const auto p = placeLabels({{{kFull}, {{5, 50}, {195, 50}, {100, 3}, {100, 50}}}}, kBounds);
  EXPECT_EQ(p[0].box, cv::Rect(80, 43, 40, 14));
  EXPECT_TRUE(p[0].clear);
}

TEST(LabelLayout, TheShorterFormIsTriedOnlyWhereTheFullTextFitsNowhere) {
  // The full text of the second label overlaps the first at every
  // candidate, the short one fits at the last; the short form
  // is not used for a label whose full text fits.
  const auto p = placeLabels(
      {{{kFull, kShort}, {{100, 50}}}, {{kFull, kShort}, {{100, 50}, {126, 50}, {128, 50}}}, {{kFull, kShort}, {{100, 80}}}},
      kBounds);
  EXPECT_EQ(p[0].form, 0u);
  EXPECT_EQ(p[1].form, 1u);
  // (126, 50) would leave it 1 pixel from the first, under the 3-pixel gap.
  EXPECT_EQ(p[1].box, cv::Rect(123, 43, 10, 14));
  EXPECT_TRUE(p[1].clear);
  EXPECT_EQ(p[2].form, 0u);
  EXPECT_TRUE(p[2].clear);
}

TEST(LabelLayout, ALabelThatFitsNowhereStaysAtItsFirstCandidateMarkedNotClear) {
  // Bounds that hold one label: the second has nowhere to go, not even
  // with a leader.
  const cv::Rect small(0, 0, 50, 20);
  const auto p = placeLabels({{{kFull}, {{25, 10}}}, {{kFull, kShort}, {{25, 10}, {27, 10}}}, {{kFull}, {}}}, small);
  EXPECT_TRUE(p[0].clear);
  EXPECT_FALSE(p[1].clear);
  EXPECT_FALSE(p[1].leader);
  EXPECT_EQ(p[1].box, cv::Rect(5, 3, 40, 14));
  EXPECT_EQ(p[1].form, 0u);
  EXPECT_TRUE(p[2].box.empty());
  EXPECT_FALSE(p[2].clear);
}

TEST(LabelLayout, ALabelCrowdedOffItsCandidatesGoesNearbyWithALeaderAndHidesNoAnchor) {
  // The second label's only candidate is under the first; nearby room is
  // taken by a third label's anchor to the right, so it goes elsewhere.
  const auto p = placeLabels({{{kFull}, {{100, 50}}}, {{kFull, kShort}, {{102, 50}}}, {{kShort}, {{150, 50}}}}, kBounds);
  ASSERT_TRUE(p[1].clear);
  EXPECT_TRUE(p[1].leader);
  EXPECT_FALSE(p[0].leader);
  EXPECT_EQ(p[1].anchor, cv::Point(102, 50));
  EXPECT_EQ(p[1].form, 0u);  // off its area, the full text
  const cv::Rect& b = p[1].box;
  EXPECT_FALSE(overlaps(cv::Rect(b.x - 3, b.y - 3, b.width + 6, b.height + 6), p[0].box));
  for (const auto& q : p) EXPECT_FALSE(b.contains(q.anchor));
  EXPECT_EQ(b & kBounds, b);
  // The nearest such place: 14 px boxes 3 px apart stack 17 px from the first.
  EXPECT_LE(std::hypot(b.x + b.width / 2 - 102, b.y + b.height / 2 - 50), 17 + 3);
}
