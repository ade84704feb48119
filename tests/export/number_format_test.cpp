#include "climbcover/export/number_format.hpp"

#include <gtest/gtest.h>

using namespace climbcover::io;

TEST(NumberFormat, FixedDecimals) {
  EXPECT_EQ(fixed(1.5, 3), "1.500");
  EXPECT_EQ(fixed(-2.25, 1), "-2.2");  // round half to even, as printf
  EXPECT_EQ(fixed(1234567.0000004, 6), "1234567.000000");
  EXPECT_EQ(fixed(0.1234567, 6), "0.123457");
  EXPECT_EQ(fixed(3.0, 0), "3");
}

TEST(NumberFormat, NegativeZeroIsZero) {
  EXPECT_EQ(fixed(-0.0, 6), "0.000000");
  EXPECT_EQ(fixed(-0.0000001, 6), "0.000000");
  EXPECT_EQ(fixed(-0.0000006, 6), "-0.000001");
}
