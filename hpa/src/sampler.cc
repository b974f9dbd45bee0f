#include "workcell/hpa/sampler.h"

#include "philox.h"

namespace workcell::hpa {

void SampleJoints(const robot::RobotModel& model, std::uint64_t seed, std::uint64_t k, robot::JointVector* q) {
  const int n = model.num_joints();
  q->resize(n);
  const std::array<std::uint32_t, 2> key = {static_cast<std::uint32_t>(seed),
                                            static_cast<std::uint32_t>(seed >> 32)};
  (*q)[0] = 0.0;  // Eq. 4: q_1 = 0; the index does not depend on joint 1.
  std::array<std::uint32_t, 4> bits{};
  for (int l = 1; l < n; ++l) {
    // One Philox block gives two uniforms: joints (1, 2) from word 0, (3, 4) from word 1, ...
    const int pair = (l - 1) / 2;
    if ((l - 1) % 2 == 0) {
      bits = Philox4x32({static_cast<std::uint32_t>(k), static_cast<std::uint32_t>(k >> 32),
                         static_cast<std::uint32_t>(pair), 0u},
                        key);
    }
    const double u = (l - 1) % 2 == 0 ? UniformFromBits(bits[0], bits[1])
                                       : UniformFromBits(bits[2], bits[3]);
    const robot::RevoluteJoint& joint = model.joints[l];
    (*q)[l] = joint.q_min + u * (joint.q_max - joint.q_min);
  }
}

SamplePoint EvaluateSample(const robot::RobotModel& model, robot::PerformanceIndex index, const robot::JointVector& q,
                           robot::KinematicsData* data) {
  robot::ForwardKinematics(model, q, data);
  robot::Jacobian J;
  robot::GeometricJacobian(model, *data, &J);
  return {data->X_BT.translation(), robot::EvaluateIndex(index, J)};
}

}  // namespace workcell::hpa
