#include "workcell/robot/kinematics.h"

namespace workcell::robot {

void ForwardKinematics(const RobotModel& model, const JointVector& q, KinematicsData* data) {
  const int n = model.num_joints();
  Eigen::Isometry3d X_BP = Eigen::Isometry3d::Identity();
  for (int i = 0; i < n; ++i) {
    const RevoluteJoint& joint = model.joints[i];
    Eigen::Isometry3d rotation = Eigen::Isometry3d::Identity();
    rotation.linear() = Eigen::AngleAxisd(q[i] + joint.offset, joint.axis_J).toRotationMatrix();
    data->X_BJ[i] = X_BP * joint.X_PJ * rotation;
    X_BP = data->X_BJ[i];
  }
  // X_NF X_FT first: a tool that leads back from the flange (the MH12's, to the wrist centre)
  // then has exactly zero offset, and p_BT is p_BN bit for bit.
  data->X_BT = X_BP * (model.X_NF * model.X_FT);
}

void GeometricJacobian(const RobotModel& model, const KinematicsData& data, Jacobian* J) {
  const int n = model.num_joints();
  J->resize(6, n);
  const Eigen::Vector3d p_BT = data.X_BT.translation();
  for (int i = 0; i < n; ++i) {
    // The rotation about axis_J leaves axis_J fixed, so the rotated frame gives the axis in B.
    const Eigen::Vector3d z_B = data.X_BJ[i].linear() * model.joints[i].axis_J;
    const Eigen::Vector3d p_BJ = data.X_BJ[i].translation();
    J->col(i).head<3>() = z_B.cross(p_BT - p_BJ);
    J->col(i).tail<3>() = z_B;
  }
}

}  // namespace workcell::robot
