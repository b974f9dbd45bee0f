// ns per sample of the HPA sampling kernels, single thread and all threads, and the whole
// `workcell hpa` job (sampling, grid, boundaries, files) against the same job written on KDL.
//
//   build/bench/hpa_kernel_bench --benchmark_counters_tabular=true
//
// "ns_per_sample" is wall time per sample over all threads of the run.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "fast_kernel.h"
#include "sampler.h"
#include "workcell/hpa/grid.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/hpa_outputs.h"
#include "workcell/io/model_file.h"

#ifdef WORKCELL_HAVE_KDL
#include <Eigen/LU>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#endif

namespace workcell::hpa {
namespace {

const robot::RobotModel& Model(const std::string& name) {
  static const robot::RobotModel mh12 =
      io::LoadRobotModel(std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml");
  static const robot::RobotModel ur5 =
      io::LoadRobotModel(std::string(WORKCELL_SOURCE_DIR) + "/models/ur5.yaml");
  return name == "ur5" ? ur5 : mh12;
}

// Wall time per sample over all threads of the run (a rate, inverted).
void ReportNsPerSample(benchmark::State& state, std::int64_t samples) {
  state.counters["time_per_sample"] = benchmark::Counter(
      static_cast<double>(samples), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ReferenceKernel(benchmark::State& state, const std::string& robot) {
  const robot::RobotModel& model = Model(robot);
  robot::KinematicsData data;
  robot::JointVector q;
  std::uint64_t k = static_cast<std::uint64_t>(state.thread_index()) << 40;
  double sink = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < kFastBlock; ++i, ++k) {
      SampleJoints(model, 1, k, &q);
      sink += EvaluateSample(model, robot::PerformanceIndex::kYoshikawa, q, &data).index;
    }
  }
  benchmark::DoNotOptimize(sink);
  ReportNsPerSample(state, state.iterations() * kFastBlock);
}

void BM_FastKernel(benchmark::State& state, const std::string& robot) {
  const FastKernel kernel(Model(robot), robot::PerformanceIndex::kYoshikawa);
  SampleBlock block;
  std::uint64_t k = static_cast<std::uint64_t>(state.thread_index()) << 40;
  for (auto _ : state) {
    kernel.Evaluate(1, k, kFastBlock, &block);
    benchmark::DoNotOptimize(block.w[0]);
    k += kFastBlock;
  }
  ReportNsPerSample(state, state.iterations() * kFastBlock);
}

// The conditioned samples of the process HPA (tool axis straight down): joints 4 and 5 solved for
// the axis in the lanes; "kept" is the share of samples whose wrist solution is within limits.
void BM_ConditionedKernel(benchmark::State& state, const std::string& robot) {
  ToolCone cone;  // straight down, tilt 0
  const FastKernel kernel(Model(robot), robot::PerformanceIndex::kYoshikawa, true, cone);
  SampleBlock block;
  std::uint64_t k = static_cast<std::uint64_t>(state.thread_index()) << 40;
  std::int64_t kept = 0;
  for (auto _ : state) {
    kernel.EvaluateInCone(1, k, kFastBlock, &block);
    for (int l = 0; l < kFastBlock; ++l) kept += block.w[l] >= 0.0 ? 1 : 0;
    k += kFastBlock;
  }
  ReportNsPerSample(state, state.iterations() * kFastBlock);
  state.counters["kept"] =
      benchmark::Counter(static_cast<double>(kept) / (state.iterations() * kFastBlock),
                         benchmark::Counter::kAvgThreads);
}

// `workcell hpa --tool-axis 0,0,-1` minus process start and files: the unconditioned HPA (two
// passes for the relative threshold) and the process HPA's conditioned pass of as many samples.
// "accepted" is the process HPA's kept samples.
void BM_ProcessHpa(benchmark::State& state) {
  const robot::RobotModel& model = Model("mh12");
  HpaOptions options;
  options.samples = state.range(0);
  options.thresholds = {0.5};
  options.tool_cone = ToolCone{};
  std::int64_t accepted = 0;
  for (auto _ : state) {
    const HpaResult result = ComputeHpa(model, options);
    accepted = result.process->accepted;
  }
  state.counters["accepted"] = static_cast<double>(accepted);
}

#ifdef WORKCELL_HAVE_KDL
// The chain as KDL segments: joint i rotates about its axis, then the fixed transform to the
// next joint (X_PJ of joint i+1, or X_NF X_FT after the last).
KDL::Frame ToKdl(const Eigen::Isometry3d& X) {
  KDL::Frame f;
  for (int r = 0; r < 3; ++r) {
    f.p(r) = X.translation()(r);
    for (int c = 0; c < 3; ++c) f.M(r, c) = X.linear()(r, c);
  }
  return f;
}

KDL::Chain ToKdlChain(const robot::RobotModel& model) {
  KDL::Chain chain;
  chain.addSegment(KDL::Segment(KDL::Joint(KDL::Joint::None), ToKdl(model.joints[0].X_PJ)));
  for (int i = 0; i < model.num_joints(); ++i) {
    const Eigen::Vector3d a = model.joints[i].axis_J;
    const Eigen::Isometry3d next =
        i + 1 < model.num_joints() ? model.joints[i + 1].X_PJ : model.X_NF * model.X_FT;
    chain.addSegment(KDL::Segment(
        KDL::Joint("j", KDL::Vector::Zero(), KDL::Vector(a.x(), a.y(), a.z()), KDL::Joint::RotAxis),
        ToKdl(next)));
  }
  return chain;
}

// One KDL sample: FK solver, Jacobian solver, LU determinant.
struct KdlSampler {
  explicit KdlSampler(const robot::RobotModel& model)
      : model(model), chain(ToKdlChain(model)), fk(chain), jac(chain), q(6), J(6) {}
  double Evaluate(std::uint64_t seed, std::uint64_t k, KDL::Frame* pose) {
    SampleJoints(model, seed, k, &q_ours);
    for (int i = 0; i < 6; ++i) q(i) = q_ours[i] + model.joints[i].offset;
    fk.JntToCart(q, *pose);
    jac.JntToJac(q, J);
    const Eigen::Map<const Eigen::Matrix<double, 6, 6>, Eigen::Unaligned> Jm(J.data.data());
    return std::abs(Eigen::Matrix<double, 6, 6>(Jm).partialPivLu().determinant());
  }
  const robot::RobotModel& model;
  KDL::Chain chain;
  KDL::ChainFkSolverPos_recursive fk;
  KDL::ChainJntToJacSolver jac;
  KDL::JntArray q;
  KDL::Jacobian J;
  robot::JointVector q_ours;
};

void BM_KdlKernel(benchmark::State& state, const std::string& robot) {
  KdlSampler sampler(Model(robot));
  KDL::Frame pose;
  {
    // The baseline must compute the same thing: compare with the reference kernel first.
    robot::KinematicsData data;
    robot::JointVector q;
    for (std::uint64_t k = 0; k < 100; ++k) {
      const double w = sampler.Evaluate(1, k, &pose);
      SampleJoints(Model(robot), 1, k, &q);
      const SamplePoint ref =
          EvaluateSample(Model(robot), robot::PerformanceIndex::kYoshikawa, q, &data);
      const Eigen::Vector3d p(pose.p.x(), pose.p.y(), pose.p.z());
      if ((p - ref.p_BT).norm() > 1e-12 || std::abs(w - ref.index) > 1e-9 * (ref.index + 1e-6)) {
        state.SkipWithError("KDL disagrees with the reference kernel");
        return;
      }
    }
  }
  std::uint64_t k = static_cast<std::uint64_t>(state.thread_index()) << 40;
  double sink = 0.0;
  for (auto _ : state) {
    for (int i = 0; i < kFastBlock; ++i, ++k) sink += sampler.Evaluate(1, k, &pose);
  }
  benchmark::DoNotOptimize(sink);
  ReportNsPerSample(state, state.iterations() * kFastBlock);
}

// The KDL program of the speed issue: 5,000,000 samples on two threads, then the grid.
void BM_WholeJobKdl(benchmark::State& state) {
  const robot::RobotModel& model = Model("mh12");
  const std::int64_t samples = state.range(0);
  for (auto _ : state) {
    const int threads = 2;
    std::vector<PerformanceGrid> grids(threads, PerformanceGrid(0.01, ReachBound(model) + 0.02));
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t) {
      pool.emplace_back([&, t] {
        KdlSampler sampler(model);
        KDL::Frame pose;
        for (std::int64_t k = t; k < samples; k += threads) {
          const double w = sampler.Evaluate(1, static_cast<std::uint64_t>(k), &pose);
          grids[t].Add(pose.p.x(), pose.p.y(), pose.p.z(), w);
        }
      });
    }
    for (auto& thread : pool) thread.join();
    grids[0].Merge(grids[1]);
    benchmark::DoNotOptimize(grids[0].count(Half::kFront, 100, 100));
  }
  ReportNsPerSample(state, state.iterations() * samples);
}
#endif

// The whole `workcell hpa` job minus process start: sampling, grid, boundaries, smoothing and
// writing hpa.json, hpa.svg and the CSV files.
void BM_WholeJobWorkcell(benchmark::State& state, SamplingKernel kernel) {
  const robot::RobotModel& model = Model("mh12");
  HpaOptions options;
  options.samples = state.range(0);
  options.thresholds = {0.5};
  options.kernel = kernel;
  const std::string out = (std::filesystem::temp_directory_path() / "workcell_bench_hpa").string();
  for (auto _ : state) {
    const HpaResult result = ComputeHpa(model, options);
    io::OutputSet set(out);
    io::WriteHpaOutputs(result, &set);
    set.Commit();
  }
  ReportNsPerSample(state, state.iterations() * options.samples);
}

const int kAllThreads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));

BENCHMARK_CAPTURE(BM_ReferenceKernel, mh12, std::string("mh12"))->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ReferenceKernel, mh12, std::string("mh12"))
    ->Threads(kAllThreads)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_FastKernel, mh12, std::string("mh12"))->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_FastKernel, mh12, std::string("mh12"))->Threads(kAllThreads)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConditionedKernel, mh12, std::string("mh12"))->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_ConditionedKernel, mh12, std::string("mh12"))
    ->Threads(kAllThreads)
    ->UseRealTime();
BENCHMARK(BM_ProcessHpa)
    ->Arg(7'600'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_ReferenceKernel, ur5, std::string("ur5"))->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_FastKernel, ur5, std::string("ur5"))->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_FastKernel, ur5, std::string("ur5"))->Threads(kAllThreads)->UseRealTime();
#ifdef WORKCELL_HAVE_KDL
BENCHMARK_CAPTURE(BM_KdlKernel, mh12, std::string("mh12"))->Threads(1)->UseRealTime();
BENCHMARK_CAPTURE(BM_KdlKernel, mh12, std::string("mh12"))->Threads(kAllThreads)->UseRealTime();
BENCHMARK_CAPTURE(BM_KdlKernel, ur5, std::string("ur5"))->Threads(1)->UseRealTime();
BENCHMARK(BM_WholeJobKdl)
    ->Arg(5'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();
#endif
BENCHMARK_CAPTURE(BM_WholeJobWorkcell, fast, SamplingKernel::kFast)
    ->Arg(5'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_WholeJobWorkcell, reference, SamplingKernel::kReference)
    ->Arg(5'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_WholeJobWorkcell, fast, SamplingKernel::kFast)
    ->Arg(50'000'000)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2)
    ->UseRealTime();

}  // namespace
}  // namespace workcell::hpa

BENCHMARK_MAIN();
