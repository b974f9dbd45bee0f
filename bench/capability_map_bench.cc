// The 4D capability map: adding samples (ns per sample, one core), building it in ComputeHpa's
// pass (the whole sampling job, both cores) and cone queries (per second, one core).
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "fast_kernel.h"
#include "workcell/hpa/capability_map.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/model_file.h"
#include "workcell/robot/kinematics.h"

namespace workcell::hpa {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

const robot::RobotModel& Mh12() {
  static const robot::RobotModel model =
      io::LoadRobotModel(std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml");
  return model;
}

// 1,048,576 of the paper's MH12 samples from the fast kernel, as blocks.
const std::vector<SampleBlock>& Blocks() {
  static const std::vector<SampleBlock> blocks = [] {
    const FastKernel kernel(Mh12(), robot::PerformanceIndex::kYoshikawa);
    std::vector<SampleBlock> out(16384);
    for (std::size_t b = 0; b < out.size(); ++b)
      kernel.Evaluate(1, b * kFastBlock, kFastBlock, &out[b]);
    return out;
  }();
  return blocks;
}

// CapabilityMap::AddBlock alone, one core: the map's share of the sampling pass.
void BM_MapAdd(benchmark::State& state) {
  const std::vector<SampleBlock>& blocks = Blocks();
  const double cell = state.range(1) / 1000.0;
  CapabilityMap map(cell, ReachBound(Mh12()) + cell, static_cast<int>(state.range(0)));
  for (auto _ : state) {
    for (const SampleBlock& block : blocks) map.AddBlock(block, kFastBlock);
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(blocks.size()) *
                          kFastBlock);
  state.counters["ns/sample"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * blocks.size() * kFastBlock,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// `workcell hpa --map` minus process start and files, one pass (an absolute threshold): the
// paper's samples, the grid and the map, on every core.
void BM_HpaWithMap(benchmark::State& state) {
  HpaOptions options;
  options.samples = state.range(0);
  options.threshold_mode = ThresholdMode::kAbsolute;
  options.thresholds = {0.2};
  options.map_bins = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const HpaResult result = ComputeHpa(Mh12(), options);
    benchmark::DoNotOptimize(result.index_max);
  }
}

// CapabilityAt: points the MH12 reaches (forward kinematics of joint values drawn within the
// limits, so every query lands in a cell of the map), random axes, a cone of range(0) deg,
// range(1) 0 for ConeRule::kTouch, 1 for kCentre; the map of 20,000,000 samples at the
// defaults (20 mm, 256 bins).
void BM_ConeQuery(benchmark::State& state) {
  static const CapabilityMap map = [] {
    HpaOptions options;
    options.samples = 20'000'000;
    options.threshold_mode = ThresholdMode::kAbsolute;
    options.thresholds = {0.2};
    options.map_bins = 16;
    return *ComputeHpa(Mh12(), options).capability;
  }();
  const ConeRule rule = state.range(1) % 2 == 0 ? ConeRule::kTouch : ConeRule::kCentre;
  // range(1) >= 2: the points along a path instead (each 5 mm from the last, as a path's
  // densified points), so that consecutive queries share cells, as place's do.
  const bool along_path = state.range(1) >= 2;
  const ConeBins cone(map.bins(), static_cast<double>(state.range(0)) * kDeg, rule);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> n;
  std::vector<Eigen::Vector3d> points(4096), axes(4096);
  robot::KinematicsData data;
  for (std::size_t k = 0; k < points.size(); ++k) {
    robot::JointVector q(6);
    for (int i = 0; i < 6; ++i) {
      const robot::RevoluteJoint& j = Mh12().joints[i];
      q[i] = j.q_min + (j.q_max - j.q_min) * std::uniform_real_distribution<double>(0, 1)(rng);
    }
    robot::ForwardKinematics(Mh12(), q, &data);
    points[k] = data.X_BT.translation();  // H = B for the MH12's DH table
    axes[k] = Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
    if (along_path && k % 64 != 0) {  // 64-point paths from a reached start, one axis each
      points[k] = points[k - 1] + Eigen::Vector3d(0.005, 0.0, 0.0);
      axes[k] = axes[k - 1];
    }
  }
  std::size_t k = 0;
  double sum = 0.0;
  for (auto _ : state) {
    sum += CapabilityAt(map, cone, Half::kFront, points[k], axes[k]);
    k = (k + 1) & 4095;
  }
  benchmark::DoNotOptimize(sum);
  state.SetItemsProcessed(state.iterations());
  state.counters["candidates"] = cone.mean_candidates();
}

BENCHMARK(BM_MapAdd)->Args({16, 20})->Args({16, 200})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_HpaWithMap)
    ->Args({20'000'000, 0})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->UseRealTime();
BENCHMARK(BM_HpaWithMap)
    ->Args({20'000'000, 16})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(5)
    ->UseRealTime();
BENCHMARK(BM_HpaWithMap)
    ->Args({100'000'000, 16})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->UseRealTime();
BENCHMARK(BM_ConeQuery)->ArgsProduct({{0, 10, 20, 45}, {0, 1, 2, 3}});

}  // namespace
}  // namespace workcell::hpa

BENCHMARK_MAIN();
