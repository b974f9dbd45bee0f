#pragma once

// A DH model's link capsule: the arm collision check's body (collision.cc) and the 3D cell's
// drawing of it (tessellation.cc's ArmBodies).
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "workcell/robot/kinematics.h"
#include "workcell/robot/robot_model.h"

namespace workcell::placement {

/// A segment with a radius in B: a capsule (a sphere when the ends coincide).
struct Segment {
  Eigen::Vector3d a, b;
  double radius = 0.0;
};

/// Ends of link i's segment in B at the frames of `data`: joint i's origin to joint i + 1's
/// (the last link's to the flange F), with RobotModel::links[i]'s radius.
inline Segment LinkSegment(const robot::RobotModel& model, const robot::KinematicsData& data,
                           int i) {
  Segment s;
  s.radius = model.links[i].radius;
  s.a = data.X_BJ[i].translation();
  const int n = model.num_joints();
  s.b = i + 1 < n ? Eigen::Vector3d(data.X_BJ[i + 1].translation())
                  : Eigen::Vector3d((data.X_BJ[n - 1] * model.X_NF).translation());
  return s;
}

/// The capsule's pose in B: centred, z along the segment (identity rotation when its ends
/// coincide).
inline Eigen::Isometry3d CapsulePose(const Segment& s) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = 0.5 * (s.a + s.b);
  const Eigen::Vector3d d = s.b - s.a;
  if (d.norm() > 1e-12) {
    X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), d).toRotationMatrix();
  }
  return X;
}

}  // namespace workcell::placement
