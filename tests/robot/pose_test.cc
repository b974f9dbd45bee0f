#include "workcell/robot/pose.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

namespace workcell::robot {
namespace {

TEST(PoseTest, RpyIsFixedAxisRollPitchYaw) {
  const double kTol = 1e-15;
  // Roll alone turns y into z.
  const Eigen::Matrix3d R_roll = RotationFromRpy({std::numbers::pi / 2, 0, 0});
  EXPECT_LT((R_roll * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), kTol);
  // R = Rz(yaw) Ry(pitch) Rx(roll): roll is applied first, about the fixed x axis.
  const Eigen::Matrix3d R = RotationFromRpy({0.1, 0.2, 0.3});
  const Eigen::Matrix3d expected = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()).matrix() *
                                   Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()).matrix() *
                                   Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitX()).matrix();
  EXPECT_LT((R - expected).norm(), kTol);
}

TEST(PoseTest, RpyRoundTrips) {
  const double kTol = 1e-12;
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> angle(-3.1, 3.1), pitch(-1.5, 1.5);
  for (int k = 0; k < 200; ++k) {
    const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    EXPECT_LT((RpyFromRotation(RotationFromRpy(rpy)) - rpy).norm(), kTol);
  }
  // At gimbal lock the rotation, not the angles, must survive.
  const Eigen::Matrix3d locked = RotationFromRpy({0.4, std::numbers::pi / 2, -0.3});
  EXPECT_LT((RotationFromRpy(RpyFromRotation(locked)) - locked).norm(), 1e-9);
}

}  // namespace
}  // namespace workcell::robot
