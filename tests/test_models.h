#pragma once

// Shared by tests: paths of the shipped model files, random joint values within a model's limits.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "workcell/robot/kinematics.h"
#include "workcell/robot/performance_index.h"
#include "workcell/robot/robot_model.h"

namespace workcell::test {

inline std::string SourcePath(const std::string& relative) {
  return std::string(WORKCELL_SOURCE_DIR) + "/" + relative;
}

/// True under scripts/sanitize.sh (WORKCELL_SANITIZED set): tests that loop for numbers rather
/// than for memory then run fewer rounds (Rounds).
inline bool Sanitized() { return std::getenv("WORKCELL_SANITIZED") != nullptr; }

/// n, or n / 20 (at least 1) under the sanitizers.
inline int Rounds(int n) { return Sanitized() ? std::max(1, n / 20) : n; }

/// Every model file shipped in models/, sorted.
inline std::vector<std::string> ShippedModels() {
  std::vector<std::string> paths;
  for (const auto& entry : std::filesystem::directory_iterator(SourcePath("models"))) {
    if (entry.path().extension() == ".yaml") paths.push_back(entry.path().string());
  }
  std::sort(paths.begin(), paths.end());
  return paths;
}

/// Joint values drawn uniformly within each joint's limits.
inline robot::JointVector RandomJoints(const robot::RobotModel& model, std::mt19937_64* rng) {
  robot::JointVector q(model.num_joints());
  for (int i = 0; i < model.num_joints(); ++i) {
    std::uniform_real_distribution<double> u(model.joints[i].q_min, model.joints[i].q_max);
    q[i] = u(*rng);
  }
  return q;
}

/// The largest Yoshikawa index over 20,000 random joint vectors within the limits (seed 7): an
/// index_max independent of the code under test (a lower bound of the true one, which is all a
/// ratio needs).
inline double SampledIndexMax(const robot::RobotModel& model) {
  std::mt19937_64 random(7);
  robot::KinematicsData data;
  robot::Jacobian J;
  double best = 0.0;
  for (int s = 0; s < 20000; ++s) {
    robot::ForwardKinematics(model, RandomJoints(model, &random), &data);
    robot::GeometricJacobian(model, data, &J);
    best = std::max(best, robot::EvaluateIndex(robot::PerformanceIndex::kYoshikawa, J));
  }
  return best;
}

}  // namespace workcell::test
