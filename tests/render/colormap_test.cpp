#include "climbcover/render/colormap.hpp"

#include <gtest/gtest.h>

#include <cmath>

using climbcover::render::colormap;

TEST(Colormap, EndsAreViridisEnds) {
  EXPECT_EQ(colormap(0), cv::Vec3b(84, 1, 68));      // BGR of (68, 1, 84)
  EXPECT_EQ(colormap(1), cv::Vec3b(37, 231, 253));   // BGR of (253, 231, 37)
  EXPECT_EQ(colormap(-3), colormap(0));
  EXPECT_EQ(colormap(7), colormap(1));
  EXPECT_EQ(colormap(NAN), colormap(0));
}

TEST(Colormap, LuminanceRisesMonotonically) {
  // What makes the scale readable in grey: brighter always means larger.
  double previous = -1;
  for (int k = 0; k <= 200; ++k) {
    const cv::Vec3b c = colormap(k / 200.0);
    const double y = 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
    EXPECT_GE(y, previous - 0.75) << k;  // rounding to 8 bits may dip by < 1
    previous = y;
  }
  EXPECT_GT(0.587 * colormap(1)[1], 0.587 * colormap(0)[1] + 100);
}
