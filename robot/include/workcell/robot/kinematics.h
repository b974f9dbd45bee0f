#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "workcell/robot/robot_model.h"

namespace workcell::robot {

/// The largest chain the fixed-capacity scratch below holds.
inline constexpr int kMaxJoints = 8;

/// Geometric Jacobian, 6 x n with n <= kMaxJoints, rows (vx vy vz wx wy wz), base frame, SI.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;
/// Joint vector (radians), n <= kMaxJoints, no heap allocation.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;

/// Reusable scratch for ForwardKinematics and GeometricJacobian (Pinocchio's Model/Data split):
/// one per thread; filling it never allocates.
struct KinematicsData {
  /// Pose of each joint's rotated frame in B, X_BJi(q).
  std::array<Eigen::Isometry3d, kMaxJoints> X_BJ;
  /// Pose of the tool reference point T in B (Eq. 5).
  Eigen::Isometry3d X_BT = Eigen::Isometry3d::Identity();
};

/// Forward kinematics (Eq. 5) of `model` at joint values `q` (radians, size n): fills every
/// joint frame and X_BT in `data`. Requires q.size() == model.num_joints() <= kMaxJoints.
void ForwardKinematics(const RobotModel& model, const JointVector& q, KinematicsData* data);

/// Geometric Jacobian (Eq. 3) at the tool reference point, from the frames ForwardKinematics
/// left in `data`: column i = [z_i x (p_T - p_i); z_i], all in B, z_i joint i's unit axis.
void GeometricJacobian(const RobotModel& model, const KinematicsData& data, Jacobian* J);

}  // namespace workcell::robot
