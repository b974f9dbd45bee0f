#pragma once

// The conditioned sampler's wrist solution (SampleJointsInCone): joints 4 and 5 for a tool axis.
// The fast kernel's lanes solve the same equations on plain arrays (fast_kernel_lanes.cc).
#include <Eigen/Core>
#include <cmath>

#include "workcell/common/input_error.h"
#include "workcell/robot/robot_model.h"

namespace workcell::hpa {

/// The model's wrist, as the tool axis sees it: z_T = R_3 P_4 Rot(a_4, theta_4) P_5
/// Rot(a_5, theta_5) P_6 Rot(a_6, theta_6) z_N.
struct WristAxes {
  Eigen::Matrix3d P4, P5;  ///< joints 4 and 5's R_PJ
  Eigen::Vector3d a4;      ///< joint 4's axis in its frame (unit)
  Eigen::Vector3d b5;      ///< P_5 a_5: joint 5's axis in joint 4's rotated frame (unit)
  Eigen::Vector3d z_N;     ///< the tool's z axis in joint 6's rotated frame, (X_NF X_FT) z
};

inline WristAxes WristAxesOf(const robot::RobotModel& model) {
  WristAxes w;
  w.P4 = model.joints[3].X_PJ.linear();
  w.P5 = model.joints[4].X_PJ.linear();
  w.a4 = model.joints[3].axis_J.normalized();
  w.b5 = w.P5 * model.joints[4].axis_J.normalized();
  w.z_N = (model.X_NF * model.X_FT).linear().col(2);
  return w;
}

/// 1 - (a4 . b5)^2 below this: joints 4 and 5 parallel, no wrist to solve.
inline constexpr double kParallelWrist = 1e-12;
/// @throws InputError naming the model when its joints 4 and 5 are parallel: conditioned
/// sampling has no wrist to solve (rejection sampling still works).
inline void RequireSolvableWrist(const robot::RobotModel& model, const WristAxes& wrist) {
  const double k = wrist.a4.dot(wrist.b5);
  if (1.0 - k * k < kParallelWrist) {
    throw InputError(model.source +
                     ": joints 4 and 5 are parallel: the wrist cannot be solved "
                     "for a tool axis (use rejection sampling for the process HPA)");
  }
}

/// |w - (b5 . w) b5|^2 below this: the tool axis along joint 5's, which then cannot turn it.
inline constexpr double kAxisAlongJoint5 = 1e-18;

/// Rot(a4, theta_4) Rot(b5, theta_5) w = v for unit a4, b5, w, v: cos and sin of both angles.
/// c = Rot(b5, theta_5) w is where the cone of w about b5 meets the cone of v about a4:
/// c = alpha a4 + beta b5 + gamma (a4 x b5), with a4 . c = a4 . v, b5 . c = b5 . w, |c| = 1
/// (Paden-Kahan subproblem 2); `upper` picks gamma's sign. Each angle then turns one vector
/// into the other about its axis (subproblem 1). False when the cones do not meet or are
/// degenerate.
inline bool SolveWrist(const Eigen::Vector3d& a4, const Eigen::Vector3d& b5,
                       const Eigen::Vector3d& w, const Eigen::Vector3d& v, bool upper, double* c4,
                       double* s4, double* c5, double* s5) {
  const double k = a4.dot(b5);
  const double one_minus_k2 = 1.0 - k * k;
  if (one_minus_k2 < kParallelWrist) return false;
  const double av = a4.dot(v), bw = b5.dot(w);
  const double alpha = (av - k * bw) / one_minus_k2;
  const double beta = (bw - k * av) / one_minus_k2;
  const double gamma2 = (1.0 - alpha * alpha - beta * beta - 2.0 * alpha * beta * k) / one_minus_k2;
  if (gamma2 < 0.0) return false;
  const double gamma = upper ? std::sqrt(gamma2) : -std::sqrt(gamma2);
  const Eigen::Vector3d c = alpha * a4 + beta * b5 + gamma * a4.cross(b5);
  // theta_5 turns w into c about b5, theta_4 turns c into v about a4.
  const Eigen::Vector3d w_p = w - bw * b5, c_p5 = c - bw * b5;
  const Eigen::Vector3d c_p4 = c - av * a4, v_p = v - av * a4;
  const double n5 = w_p.squaredNorm(), n4 = c_p4.squaredNorm();
  if (n5 < kAxisAlongJoint5 || n4 < kAxisAlongJoint5) return false;
  const double x5 = w_p.dot(c_p5), y5 = b5.dot(w_p.cross(c_p5));
  const double x4 = c_p4.dot(v_p), y4 = a4.dot(c_p4.cross(v_p));
  const double r5 = std::hypot(x5, y5), r4 = std::hypot(x4, y4);
  *c5 = x5 / r5;
  *s5 = y5 / r5;
  *c4 = x4 / r4;
  *s4 = y4 / r4;
  return true;
}

}  // namespace workcell::hpa
