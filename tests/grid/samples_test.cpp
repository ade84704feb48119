#include "climbcover/grid/samples.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace climbcover;

TEST(PackedSamples, SequentialBuildKeepsCellsApart) {
  PackedSamples p(3);
  p.push({1.0f, label::kFuselage});
  p.push({2.0f, label::kWindow});
  p.endCell();
  p.endCell();  // an empty cell
  p.push({3.0f, label::kWing});
  p.endCell();
  ASSERT_EQ(p.cells(), 3u);
  std::vector<SurfaceSample> out{{9.0f, label::kHatch}};
  p.gather(0, out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[0].rho, 1.0f);
  EXPECT_EQ(out[1].label, label::kWindow);
  p.gather(1, out);
  EXPECT_TRUE(out.empty());  // replaced, not appended
  p.gather(2, out);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].label, label::kWing);
}

TEST(PackedSamples, CompressedRowsAreChecked) {
  std::vector<SurfaceSample> s(3);
  EXPECT_NO_THROW(PackedSamples({0, 1, 3}, s));
  EXPECT_EQ(PackedSamples({0, 1, 3}, s).cells(), 2u);
  EXPECT_THROW(PackedSamples({0, 2, 1, 3}, s), std::invalid_argument);
  EXPECT_THROW(PackedSamples({1, 3}, s), std::invalid_argument);
  EXPECT_THROW(PackedSamples({0, 2}, s), std::invalid_argument);
  EXPECT_THROW(PackedSamples({}, s), std::invalid_argument);
}
