#include "workcell/robot/pose.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

namespace workcell::robot {

namespace {

// cos and sin of `angle` when it is a quarter turn k pi/2 to within a few ulps (what a file's 90
// or 180 deg becomes in radians), exactly 0 and +-1; nullopt otherwise.
std::optional<std::pair<double, double>> QuarterTurnCosSin(double angle) {
  constexpr double kQuarter = std::numbers::pi / 2;
  const double k = std::nearbyint(angle / kQuarter);
  if (std::abs(angle - k * kQuarter) >
      4 * std::numeric_limits<double>::epsilon() * std::max(1.0, std::abs(angle))) {
    return std::nullopt;
  }
  switch (static_cast<int>(std::fmod(std::fmod(k, 4.0) + 4.0, 4.0))) {
    case 0:
      return std::pair{1.0, 0.0};
    case 1:
      return std::pair{0.0, 1.0};
    case 2:
      return std::pair{-1.0, 0.0};
    default:
      return std::pair{0.0, -1.0};
  }
}

}  // namespace

Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy) {
  const auto roll = QuarterTurnCosSin(rpy.x());
  const auto pitch = QuarterTurnCosSin(rpy.y());
  const auto yaw = QuarterTurnCosSin(rpy.z());
  if (roll && pitch && yaw) {
    // Quarter turns only: R = Rz(y) Ry(p) Rx(r) written out with exact cosines and sines, so
    // that its entries are exactly 0 and +-1 and a pose composed with its inverse is exactly
    // the identity (a flange and the tool that leads back to the wrist centre, say).
    const auto [cr, sr] = *roll;
    const auto [cp, sp] = *pitch;
    const auto [cy, sy] = *yaw;
    Eigen::Matrix3d R;
    R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
        sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
        -sp, cp * sr, cp * cr;
    return R;
  }
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = sin y cos p, R(0,0) = cos y cos p.
  // atan2 rather than asin keeps pitch accurate near +-pi/2.
  const double cp = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cp);
  if (cp < 1e-12) {
    // Gimbal lock: only yaw - sign(p) roll is defined; put it all in yaw.
    const double yaw = std::atan2(-R(0, 1), R(1, 1));
    return {0.0, pitch, yaw};
  }
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = RotationFromRpy(rpy);
  X.translation() = xyz;
  return X;
}

}  // namespace workcell::robot
