#include "climbcover/export/number_format.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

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

// The integer fast path must give to_chars' characters digit for digit,
// including exact ties (k / 2^n, rounded half to even), subnormals, both
// signs and the edge of its range, 2^31.
TEST(NumberFormat, FastPathMatchesToCharsDigitForDigit) {
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> expo(-40, 31);
  std::vector<double> values = {0.0, -0.0, 0.5, 1.5, 2.5, -2.5, 0.0078125, -0.0078125, 1.0 / 1024, 5e-7, -5e-7,
                                4.9e-324, 2147483647.9999998, -2147483647.9999998, 2147483648.0, 3e9, 123.456};
  for (int k = 0; k < 50000; ++k) values.push_back(std::ldexp(unit(rng), expo(rng)));
  for (int k = 1; k < 4096; ++k) values.push_back(double(k) / 4096.0 + double(k % 7));  // ties at every decimal count
  for (int decimals = 0; decimals <= 10; ++decimals)
    for (double v : values) {
      std::string fast, exact;
      appendFixed(fast, v, decimals);
      appendFixedExact(exact, v, decimals);
      ASSERT_EQ(fast, exact) << std::hexfloat << v << " with " << decimals << " decimals";
    }
}
