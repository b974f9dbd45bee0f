// Inverse-kinematics solves per second on one core: the closed forms (ortho-parallel arms with a
// spherical wrist; three parallel axes, the UR5, and the same with axes 5 and 6 apart, which
// takes the quartic) and the numerical solver (any 6R: a UR5 with a skewed axis 3, the MH12).
//
//   build/bench/ik_bench --benchmark_counters_tabular=true
//
// "solves_per_second" counts SolveIk calls; each pose is the FK of uniform random joints
// within the limits (fixed seed), cycled through a table of 1024.
#include <benchmark/benchmark.h>

#include <memory>
#include <random>
#include <string>
#include <vector>

#include "workcell/io/model_file.h"
#include "workcell/robot/inverse_kinematics.h"

namespace workcell::robot {
namespace {

// A model file, or "ur5.yaml:offset_wrist" (axis 6 moved 30 mm off axis 5: the quartic) and
// "ur5.yaml:skewed" (axis 3 tipped 1 deg: no closed form).
const RobotModel& Model(const std::string& name) {
  static std::vector<std::pair<std::string, RobotModel>> cache;
  for (const auto& [cached, model] : cache) {
    if (cached == name) return model;
  }
  const std::string file = name.substr(0, name.find(':'));
  RobotModel model = io::LoadRobotModel(std::string(WORKCELL_SOURCE_DIR) + "/models/" + file);
  if (name.ends_with(":offset_wrist")) {
    model.joints[5].X_PJ.translation() +=
        model.joints[5].X_PJ.linear() * Eigen::Vector3d(0.03, 0.0, 0.0);
  } else if (name.ends_with(":skewed")) {
    model.joints[2].X_PJ =
        model.joints[2].X_PJ * Eigen::AngleAxisd(0.01745329251994330, Eigen::Vector3d::UnitX());
  }
  cache.emplace_back(name, std::move(model));
  return cache.back().second;
}

std::vector<Eigen::Isometry3d> Poses(const RobotModel& model, int count) {
  std::mt19937_64 rng(1);
  std::vector<Eigen::Isometry3d> poses;
  KinematicsData kd;
  JointVector q(6);
  for (int t = 0; t < count; ++t) {
    for (int j = 0; j < 6; ++j) {
      std::uniform_real_distribution<double> u(model.joints[j].q_min, model.joints[j].q_max);
      q[j] = u(rng);
    }
    ForwardKinematics(model, q, &kd);
    poses.push_back(kd.X_BT);
  }
  return poses;
}

void Solve(benchmark::State& state, const std::string& file, IkMethod method,
           PerformanceIndex index, bool turns) {
  const RobotModel& model = Model(file);
  const std::vector<Eigen::Isometry3d> poses = Poses(model, 1024);
  auto data = std::make_unique<IkData>(model);
  IkOptions options;
  options.method = method;
  options.index = index;
  options.enumerate_turns = turns;
  std::size_t k = 0;
  long solutions = 0;
  for (auto _ : state) {
    const IkSummary summary = SolveIk(model, poses[k++ & 1023], options, data.get());
    solutions += summary.num_solutions;
    benchmark::DoNotOptimize(data->solutions[0].q.data());
  }
  state.counters["solves_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["solutions_per_solve"] =
      static_cast<double>(solutions) / static_cast<double>(state.iterations());
}

BENCHMARK_CAPTURE(Solve, closed_form_mh12, "motoman_mh12.yaml", IkMethod::kClosedForm,
                  PerformanceIndex::kYoshikawa, true);
BENCHMARK_CAPTURE(Solve, closed_form_kr16, "kuka_kr16_2.yaml", IkMethod::kClosedForm,
                  PerformanceIndex::kYoshikawa, true);
BENCHMARK_CAPTURE(Solve, closed_form_irb2400, "abb_irb2400.yaml", IkMethod::kClosedForm,
                  PerformanceIndex::kYoshikawa, true);
BENCHMARK_CAPTURE(Solve, closed_form_mh12_no_turns, "motoman_mh12.yaml", IkMethod::kClosedForm,
                  PerformanceIndex::kYoshikawa, false);
BENCHMARK_CAPTURE(Solve, closed_form_mh12_inverse_condition, "motoman_mh12.yaml",
                  IkMethod::kClosedForm, PerformanceIndex::kInverseCondition, true);
BENCHMARK_CAPTURE(Solve, closed_form_ur5, "ur5.yaml", IkMethod::kClosedForm,
                  PerformanceIndex::kYoshikawa, true);
BENCHMARK_CAPTURE(Solve, closed_form_ur5_no_turns, "ur5.yaml", IkMethod::kClosedForm,
                  PerformanceIndex::kYoshikawa, false);
BENCHMARK_CAPTURE(Solve, closed_form_ur5_offset_wrist_no_turns, "ur5.yaml:offset_wrist",
                  IkMethod::kClosedForm, PerformanceIndex::kYoshikawa, false);
BENCHMARK_CAPTURE(Solve, numerical_ur5_skewed, "ur5.yaml:skewed", IkMethod::kNumerical,
                  PerformanceIndex::kYoshikawa, true);
BENCHMARK_CAPTURE(Solve, numerical_mh12, "motoman_mh12.yaml", IkMethod::kNumerical,
                  PerformanceIndex::kYoshikawa, true);

}  // namespace
}  // namespace workcell::robot

BENCHMARK_MAIN();
