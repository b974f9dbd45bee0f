#include "workcell/placement/region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

namespace workcell::placement {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
const double kTol = 1e-12;

std::vector<Eigen::Vector2d> Rectangle(double r0, double r1, double z0, double z1) {
  return {{r0, z0}, {r1, z0}, {r1, z1}, {r0, z1}};
}

// A point of B from azimuth (deg), r and z.
Eigen::Vector3d AtAzimuth(double phi_deg, double r, double z) {
  return {r * std::cos(phi_deg * kDeg), r * std::sin(phi_deg * kDeg), z};
}

// Front profile: r in [1, 2], z in [0, 1]; back profile: r in [0.5, 0.8], z in [0, 1]; joint 1
// turns within +-170 deg, like the MH12: the front reaches azimuths [-170, 170], the back
// [10, 350].
HpaRegion TestRegion() {
  return HpaRegion({Rectangle(1, 2, 0, 1)}, {Rectangle(0.5, 0.8, 0, 1)}, -170 * kDeg, 170 * kDeg);
}

TEST(SignedDistanceToLoopsTest, HandComputedCases) {
  const Loops square = {Rectangle(1, 2, 0, 1)};
  EXPECT_NEAR(SignedDistanceToLoops(square, {1.5, 0.5}), 0.5, kTol);
  EXPECT_NEAR(SignedDistanceToLoops(square, {1.9, 0.5}), 0.1, kTol);
  EXPECT_NEAR(SignedDistanceToLoops(square, {2.5, 0.5}), -0.5, kTol);
  EXPECT_NEAR(SignedDistanceToLoops(square, {3.0, 2.0}), -std::sqrt(2.0), kTol);
  // Two loops: the union.
  const Loops two = {Rectangle(1, 2, 0, 1), Rectangle(1, 2, 2, 3)};
  EXPECT_NEAR(SignedDistanceToLoops(two, {1.5, 1.5}), -0.5, kTol);
  EXPECT_NEAR(SignedDistanceToLoops(two, {1.5, 2.25}), 0.25, kTol);
  EXPECT_EQ(SignedDistanceToLoops({}, {1.5, 0.5}), -std::numeric_limits<double>::infinity());
}

TEST(AzimuthSectorTest, MembershipAndDistance) {
  const AzimuthSector dut(-170 * kDeg, 170 * kDeg);
  EXPECT_FALSE(dut.full());
  EXPECT_TRUE(dut.Contains(1, 0));
  EXPECT_FALSE(dut.Contains(-1, 0));     // 180 deg: the dead sector
  EXPECT_FALSE(dut.Contains(-1, -0.1));  // -174 deg
  EXPECT_FALSE(dut.Contains(-1, 0.15));  // 171.5 deg
  EXPECT_TRUE(dut.Contains(-1, 0.2));    // 168.7 deg
  EXPECT_TRUE(dut.Contains(0, 1));
  // Inside, far from both edges (both more than 90 deg away): the distance to the axis.
  EXPECT_NEAR(dut.SignedDistance(2, 0), 2.0, kTol);
  // Inside near the +170 edge: r sin(5 deg).
  const Eigen::Vector3d p = AtAzimuth(165, 1.0, 0.0);
  EXPECT_NEAR(dut.SignedDistance(p.x(), p.y()), std::sin(5 * kDeg), kTol);
  // Outside in the dead sector, 10 deg from either edge.
  EXPECT_NEAR(dut.SignedDistance(-1.5, 0), -1.5 * std::sin(10 * kDeg), kTol);
  const AzimuthSector full(-kPi, kPi);
  EXPECT_TRUE(full.full());
  EXPECT_TRUE(full.Contains(-1, 0));
  EXPECT_EQ(full.SignedDistance(-1, 0), std::numeric_limits<double>::infinity());
  // A narrow sector (less than a half turn).
  const AzimuthSector narrow(10 * kDeg, 50 * kDeg);
  EXPECT_TRUE(narrow.Contains(1, 0.5));  // 26.6 deg
  EXPECT_FALSE(narrow.Contains(1, 0));
  EXPECT_FALSE(narrow.Contains(-1, -0.5));  // the opposite direction
  const Eigen::Vector3d q = AtAzimuth(30, 2.0, 0.0);
  EXPECT_NEAR(narrow.SignedDistance(q.x(), q.y()), 2 * std::sin(20 * kDeg), kTol);
  const Eigen::Vector3d behind = AtAzimuth(210, 2.0, 0.0);  // opposite: nearest is the axis
  EXPECT_NEAR(narrow.SignedDistance(behind.x(), behind.y()), -2.0, kTol);
}

TEST(HpaRegionTest, DeadSectorRejectsWhatTheFrontProfileWouldAccept) {
  const HpaRegion dut = TestRegion();
  // (r, z) = (1.5, 0.5) lies in the front profile, but at 180 deg joint 1 cannot turn there, and
  // the back profile does not hold r = 1.5.
  EXPECT_TRUE(dut.Contains(AtAzimuth(0, 1.5, 0.5)));
  EXPECT_TRUE(dut.Contains(AtAzimuth(169, 1.5, 0.5)));
  EXPECT_FALSE(dut.Contains(AtAzimuth(180, 1.5, 0.5)));
  EXPECT_FALSE(dut.Contains(AtAzimuth(-175, 1.5, 0.5)));
  EXPECT_LT(dut.SignedDistance(AtAzimuth(180, 1.5, 0.5)), 0.0);
  // 5 deg past the edge: the sector distance r sin(5 deg) decides.
  EXPECT_NEAR(dut.SignedDistance(AtAzimuth(175, 1.5, 0.5)), -1.5 * std::sin(5 * kDeg), kTol);
}

TEST(HpaRegionTest, PointsOnlyTheBackProfileAccepts) {
  const HpaRegion dut = TestRegion();
  // r = 0.6 is only in the back profile, which joint 1 turns to [10, 350] deg.
  EXPECT_TRUE(dut.Contains(AtAzimuth(180, 0.6, 0.5)));
  EXPECT_TRUE(dut.Contains(AtAzimuth(90, 0.6, 0.5)));
  EXPECT_FALSE(dut.Contains(AtAzimuth(0, 0.6, 0.5)));
  EXPECT_FALSE(dut.Contains(AtAzimuth(5, 0.6, 0.5)));
  EXPECT_NEAR(dut.SignedDistance(AtAzimuth(180, 0.6, 0.5)), 0.1, kTol);  // r = 0.5 edge
  EXPECT_NEAR(dut.SignedDistance(AtAzimuth(5, 0.6, 0.5)), -0.6 * std::sin(5 * kDeg), kTol);
  // And the front profile at the front: the profile distance, the sector being far away.
  EXPECT_NEAR(dut.SignedDistance(AtAzimuth(0, 1.5, 0.5)), 0.5, kTol);
  EXPECT_NEAR(dut.SignedDistance(AtAzimuth(30, 1.5, 1.2)), -0.2, kTol);
}

TEST(HpaRegionTest, MembershipAgreesWithTheSignAndDistanceIsLipschitz) {
  const HpaRegion dut = TestRegion();
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-2.5, 2.5), uz(-0.5, 1.5);
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), uz(rng));
    const double d = dut.SignedDistance(p);
    if (std::abs(d) > 1e-9) {
      EXPECT_EQ(dut.Contains(p), d > 0) << p.transpose();
    }
    const Eigen::Vector3d q = p + 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    EXPECT_LE(std::abs(dut.SignedDistance(q) - d), (q - p).norm() + 1e-12);
  }
}

TEST(FastRegionDistanceTest, MatchesTheExactDistanceToWithinTheLatticeStep) {
  // A profile with slanted edges and corners, like a real HPA.
  const Loops front = {{{0.6, -0.8}, {1.4, -0.5}, {1.6, 0.3}, {1.2, 0.9}, {0.7, 0.6}, {0.9, 0.0}}};
  const Loops back = {Rectangle(0.5, 0.8, 0, 1)};
  const HpaRegion exact(front, back, -170 * kDeg, 170 * kDeg);
  const double step = 0.005;
  const FastRegionDistance dut(exact, step);
  // Within the tables (the profiles' box plus the 0.25 m margin).
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.8, 1.8), uz(-1.0, 1.1);
  double worst = 0.0;
  for (int k = 0; k < 50000; ++k) {
    const Eigen::Vector3d p(u(rng), u(rng), uz(rng));
    if (std::hypot(p.x(), p.y()) > 1.8) continue;
    const double e = exact.SignedDistance(p), f = dut.SignedDistance(p);
    worst = std::max(worst, std::abs(e - f));
    if (std::abs(e) > step) {
      EXPECT_EQ(f > 0, e > 0) << p.transpose();
    }
  }
  EXPECT_LT(worst, step);
  std::printf("fast region distance: worst error %.2e m with a %.3f m lattice\n", worst, step);
  // Beyond the tables (more than the margin away) it is still negative and continuous.
  EXPECT_LT(dut.SignedDistance({5.0, 0.0, 0.0}), -3.0);
}

}  // namespace
}  // namespace workcell::placement
