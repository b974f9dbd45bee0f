#include "atan2.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

namespace workcell::robot::internal {
namespace {

// The bound the header states (rad).
const double kTol = 5e-16;

TEST(Atan2Test, TableIsAtanOfSixteenths) {
  for (int k = 0; k <= 16; ++k) {
    EXPECT_NEAR(kAtanSixteenths[k], std::atan(k / 16.0), 1e-17) << "k = " << k;
  }
}

TEST(Atan2Test, MatchesStdAtan2OnTheUnitCircle) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi);
  double worst = 0.0;
  for (int i = 0; i < 2'000'000; ++i) {
    const double a = angle(rng);
    const double c = std::cos(a), s = std::sin(a);
    worst = std::max(worst, std::abs(Atan2(s, c) - std::atan2(s, c)));
  }
  EXPECT_LT(worst, kTol);
}

TEST(Atan2Test, MatchesStdAtan2AtAnyScaleAndAtTheTableBreakpoints) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-300, 300);
  double worst = 0.0;
  for (int i = 0; i < 1'000'000; ++i) {
    const double x = std::ldexp(mantissa(rng), exponent(rng));
    const double y = std::ldexp(mantissa(rng), exponent(rng));
    worst = std::max(worst, std::abs(Atan2(y, x) - std::atan2(y, x)));
  }
  // Ratios at and around k/16 + 1/32, where the nearest sixteenth changes.
  for (int k = 0; k <= 32; ++k) {
    for (double d : {-1e-15, 0.0, 1e-15}) {
      const double t = k / 32.0 + d;
      if (t < 0.0) continue;
      for (double sx : {1.0, -1.0}) {
        for (double sy : {1.0, -1.0}) {
          worst = std::max(worst, std::abs(Atan2(sy * t, sx) - std::atan2(sy * t, sx)));
          worst = std::max(worst, std::abs(Atan2(sy, sx * t) - std::atan2(sy, sx * t)));
        }
      }
    }
  }
  EXPECT_LT(worst, kTol);
}

TEST(Atan2Test, AxesSignedZerosAndNonFiniteAreStdAtan2s) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double cases[][2] = {
      {0.0, 1.0},  {1.0, 0.0},   {0.0, -1.0},    {-0.0, -1.0}, {-1.0, 0.0},   {-0.0, 1.0},
      {0.0, 0.0},  {-0.0, 0.0},  {0.0, -0.0},    {1.0, 1.0},   {-1.0, -1.0},  {kInf, 1.0},
      {1.0, kInf}, {kInf, kInf}, {-kInf, -kInf}, {1.0, -kInf}, {1e-310, 1.0}, {1.0, 1e-310}};
  for (const auto& [y, x] : cases) {
    EXPECT_NEAR(Atan2(y, x), std::atan2(y, x), kTol) << "y = " << y << ", x = " << x;
    EXPECT_EQ(std::signbit(Atan2(y, x)), std::signbit(std::atan2(y, x)))
        << "y = " << y << ", x = " << x;
  }
  EXPECT_EQ(Atan2(0.0, -1.0), std::numbers::pi);
  EXPECT_EQ(Atan2(-0.0, -1.0), -std::numbers::pi);
  EXPECT_EQ(Atan2(1.0, 0.0), std::numbers::pi / 2);
  EXPECT_TRUE(std::isnan(Atan2(std::nan(""), 1.0)));
  EXPECT_TRUE(std::isnan(Atan2(1.0, std::nan(""))));
}

}  // namespace
}  // namespace workcell::robot::internal
