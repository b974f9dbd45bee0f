#include "workcell/hpa/polygon.h"

#include <gtest/gtest.h>

namespace workcell::hpa {
namespace {

constexpr double kTol = 1e-15;

TEST(PolygonTest, SignedAreaFollowsTheWinding) {
  const std::vector<Eigen::Vector2d> ccw = {{0, 0}, {2, 0}, {2, 1}, {0, 1}};
  EXPECT_NEAR(SignedArea(ccw), 2.0, kTol);
  const std::vector<Eigen::Vector2d> cw(ccw.rbegin(), ccw.rend());
  EXPECT_NEAR(SignedArea(cw), -2.0, kTol);
  EXPECT_EQ(SignedArea({}), 0.0);
  EXPECT_EQ(SignedArea({{1, 1}, {2, 2}}), 0.0);
}

TEST(PolygonTest, ContainsByTheEvenOddRule) {
  // An L shape: the notch is outside.
  const std::vector<Eigen::Vector2d> l = {{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}};
  EXPECT_TRUE(Contains(l, {0.5, 0.5}));
  EXPECT_TRUE(Contains(l, {0.5, 1.5}));
  EXPECT_TRUE(Contains(l, {1.5, 0.5}));
  EXPECT_FALSE(Contains(l, {1.5, 1.5}));
  EXPECT_FALSE(Contains(l, {-0.1, 0.5}));
  EXPECT_FALSE(Contains({}, {0, 0}));
}

}  // namespace
}  // namespace workcell::hpa
