#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "workcell/robot/kinematics.h"
#include "workcell/robot/performance_index.h"
#include "workcell/robot/robot_model.h"

namespace workcell::hpa {

/// Joint vector of Monte Carlo sample number `k` (Eq. 4): q_1 = 0 and, for l > 1,
/// q_l = q_l,low + u_l (q_l,up - q_l,low) with u_l in [0, 1) from Philox4x32-10 keyed by `seed`,
/// counter (k, l / 2). A pure function of (model limits, seed, k): no stream state, so blocks of
/// samples can be drawn in any order on any thread.
void SampleJoints(const robot::RobotModel& model, std::uint64_t seed, std::uint64_t k, robot::JointVector* q);

/// What one sample contributes to the HPA: the reference point in B and its index value.
struct SamplePoint {
  Eigen::Vector3d p_BT = Eigen::Vector3d::Zero();
  double index = 0.0;
};

/// The plain reference kernel, one sample at a time: FK (Eq. 5), Jacobian (Eq. 3) and the index
/// (Eq. 1-2). Readable rather than fast; faster kernels are held to it in tests.
SamplePoint EvaluateSample(const robot::RobotModel& model, robot::PerformanceIndex index, const robot::JointVector& q,
                           robot::KinematicsData* data);

}  // namespace workcell::hpa
