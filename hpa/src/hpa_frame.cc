#include "workcell/hpa/hpa_frame.h"

#include <cmath>

#include "workcell/robot/kinematics.h"

namespace workcell::hpa {

Eigen::Isometry3d HpaFrame(const robot::RobotModel& model) {
  constexpr double kTol = 1e-9;
  if (model.joints.empty()) return Eigen::Isometry3d::Identity();
  const robot::RevoluteJoint& j1 = model.joints.front();
  const Eigen::Vector3d z_H = (j1.X_PJ.linear() * j1.axis_J).normalized();
  const Eigen::Vector3d p = j1.X_PJ.translation();
  const Eigen::Vector3d origin = p - p.dot(z_H) * z_H;
  // On B's z axis, up or down: B's own cylindrical coordinates (Joint1Sense gives the sense).
  if (std::abs(std::abs(z_H.z()) - 1.0) < kTol && origin.norm() < kTol) {
    return Eigen::Isometry3d::Identity();
  }
  // Towards the arm at q1 = 0: joint 2's origin, seen from the axis.
  Eigen::Vector3d x_H = Eigen::Vector3d::Zero();
  if (model.joints.size() > 1) {
    robot::JointVector q = robot::JointVector::Zero(model.num_joints());
    robot::KinematicsData data;
    robot::ForwardKinematics(model, q, &data);
    const Eigen::Vector3d d = data.X_BJ[1].translation() - origin;
    x_H = d - d.dot(z_H) * z_H;
  }
  if (x_H.norm() < kTol) x_H = Eigen::Vector3d::UnitX() - z_H.x() * z_H;
  if (x_H.norm() < kTol) x_H = Eigen::Vector3d::UnitY() - z_H.y() * z_H;
  x_H.normalize();
  Eigen::Isometry3d X_BH = Eigen::Isometry3d::Identity();
  X_BH.linear().col(0) = x_H;
  X_BH.linear().col(1) = z_H.cross(x_H);
  X_BH.linear().col(2) = z_H;
  X_BH.translation() = origin;
  return X_BH;
}

int Joint1Sense(const robot::RobotModel& model) {
  if (model.joints.empty()) return 1;
  const robot::RevoluteJoint& j1 = model.joints.front();
  const Eigen::Vector3d axis_B = j1.X_PJ.linear() * j1.axis_J;
  const Eigen::Vector3d z_H = HpaFrame(model).linear().col(2);
  return axis_B.dot(z_H) < 0.0 ? -1 : 1;
}

}  // namespace workcell::hpa
