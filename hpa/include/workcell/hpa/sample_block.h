#pragma once

// The fast kernel's output, plain data without Eigen: the vectorised lanes are compiled for the
// host CPU in a translation unit of their own, and Eigen objects must never cross into it.
#include <array>

namespace workcell::hpa {

/// Samples per call of FastKernel::Evaluate.
inline constexpr int kFastBlock = 64;

/// Output of one block, structure of arrays: reference point (m, in the HPA frame H), index
/// and the tool's z axis (unit, in H) per sample. A conditioned sample that was dropped
/// (SampleJointsInCone false) has index w = -1.
struct SampleBlock {
  alignas(64) std::array<double, kFastBlock> x;
  alignas(64) std::array<double, kFastBlock> y;
  alignas(64) std::array<double, kFastBlock> z;
  alignas(64) std::array<double, kFastBlock> w;
  alignas(64) std::array<double, kFastBlock> ax;
  alignas(64) std::array<double, kFastBlock> ay;
  alignas(64) std::array<double, kFastBlock> az;
};

}  // namespace workcell::hpa
