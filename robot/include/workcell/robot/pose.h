#pragma once

#include <Eigen/Geometry>

namespace workcell::robot {

/// R = Rz(yaw) Ry(pitch) Rx(roll): fixed-axis roll, pitch, yaw as in URDF (radians). When all
/// three angles are quarter turns (k pi/2 within 4 ulps, as 90 or 180 deg from a file become),
/// the entries are exactly 0 and +-1, so a pose and the one written to undo it compose to the
/// identity bit for bit.
Eigen::Matrix3d RotationFromRpy(const Eigen::Vector3d& rpy);

/// Inverse of RotationFromRpy, pitch in [-pi/2, pi/2]; at pitch = +-pi/2 roll is set to 0.
Eigen::Vector3d RpyFromRotation(const Eigen::Matrix3d& R);

/// Pose from translation (metres) and rpy (radians).
Eigen::Isometry3d PoseFromXyzRpy(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy);

}  // namespace workcell::robot
