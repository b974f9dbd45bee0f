#include "workcell/common/number_format.h"

#include <gtest/gtest.h>

#include <limits>

namespace workcell {
namespace {

TEST(NumberFormatTest, ShortestRoundTrips) {
  EXPECT_EQ(FormatShortest(0.5), "0.5");
  EXPECT_EQ(FormatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatShortest(-0.0), "0");
  EXPECT_EQ(FormatShortest(1e-7), "1e-07");
  EXPECT_EQ(FormatShortest(std::numeric_limits<double>::max()), "1.7976931348623157e+308");
  EXPECT_EQ(FormatShortest(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(FormatShortest(-std::numeric_limits<double>::infinity()), "null");
}

TEST(NumberFormatTest, FixedDropsTrailingZerosAndNeverTruncates) {
  EXPECT_EQ(FormatFixed(0.25, 6), "0.25");
  EXPECT_EQ(FormatFixed(2.0, 6), "2");
  EXPECT_EQ(FormatFixed(-0.0000001, 6), "0");
  EXPECT_EQ(FormatFixed(1.2345678, 3), "1.235");
  // 1e58 and more overflowed a 64-byte buffer: the text must be the number, whole.
  EXPECT_EQ(FormatFixed(1e58, 6), "1e+58");
  EXPECT_EQ(FormatFixed(123456789012345.678, 2), "123456789012345.67");
  EXPECT_EQ(FormatFixed(1e300, 9), "1e+300");
  EXPECT_EQ(FormatFixed(-std::numeric_limits<double>::max(), 6), "-1.7976931348623157e+308");
  EXPECT_EQ(FormatFixed(std::numeric_limits<double>::infinity(), 3), "null");
}

TEST(NumberFormatTest, MessagesShowNumbersAsWritten) {
  EXPECT_EQ(FormatNumber(60), "60");
  EXPECT_EQ(FormatNumber(400000), "400000");
  EXPECT_EQ(FormatNumber(0.001), "0.001");
  EXPECT_EQ(FormatNumber(-2.5), "-2.5");
  EXPECT_EQ(FormatNumber(0.0), "0");
  EXPECT_EQ(FormatNumber(1e300), "1e+300");
  EXPECT_EQ(FormatNumber(3e-9), "3e-09");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(FormatNumber(std::numeric_limits<double>::quiet_NaN()), "nan");
}

}  // namespace
}  // namespace workcell
