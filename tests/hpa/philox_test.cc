#include "philox.h"

#include <gtest/gtest.h>

#include <cmath>

namespace workcell::hpa {
namespace {

using Block = std::array<std::uint32_t, 4>;

// Known-answer vectors published with Random123 (Salmon et al. 2011), kat_vectors.
TEST(PhiloxTest, KnownAnswers) {
  EXPECT_EQ(Philox4x32({0, 0, 0, 0}, {0, 0}),
            (Block{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(Philox4x32({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}),
            (Block{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(Philox4x32({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}),
            (Block{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(PhiloxTest, UniformFromBitsSpansTheUnitInterval) {
  EXPECT_EQ(UniformFromBits(0, 0), 0.0);
  const double top = UniformFromBits(0xffffffff, 0xffffffff);
  EXPECT_LT(top, 1.0);
  EXPECT_GT(top, 1.0 - 1e-15);
  EXPECT_DOUBLE_EQ(UniformFromBits(0x80000000, 0), 0.5);
}

TEST(PhiloxTest, UniformsHaveTheRightMoments) {
  // Mean 1/2 and variance 1/12 of 200000 draws, within 5 standard errors.
  const int n = 200000;
  double sum = 0.0, sum2 = 0.0;
  for (int k = 0; k < n; ++k) {
    const Block b = Philox4x32({static_cast<std::uint32_t>(k), 0, 0, 0}, {7, 0});
    const double u = UniformFromBits(b[0], b[1]);
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n;
  const double var = sum2 / n - mean * mean;
  EXPECT_NEAR(mean, 0.5, 5.0 * std::sqrt(1.0 / 12.0 / n));
  EXPECT_NEAR(var, 1.0 / 12.0, 5.0 * std::sqrt(1.0 / 180.0 / n));
}

}  // namespace
}  // namespace workcell::hpa
