// Point queries per second of the revolved HPA region's signed distance: the exact version
// (polygon and sector distances) and the fast one (bilinear tables) that optimisation uses.
#include <benchmark/benchmark.h>

#include <random>
#include <string>
#include <vector>

#include "workcell/hpa/hpa.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/model_file.h"
#include "workcell/placement/region.h"

namespace workcell::placement {
namespace {

const HpaRegion& Mh12Region() {
  static const HpaRegion region = [] {
    const robot::RobotModel model =
        io::LoadRobotModel(std::string(WORKCELL_SOURCE_DIR) + "/models/motoman_mh12.yaml");
    hpa::HpaOptions options;
    options.samples = 2'000'000;
    const HpaProfileSet set = ProfileSetFromResult(hpa::ComputeHpa(model, options), 0.5);
    return HpaRegion(set.front, set.back, model.joints[0].q_min, model.joints[0].q_max);
  }();
  return region;
}

// Query points spread over the robot's surroundings, 2 m around the base.
const std::vector<Eigen::Vector3d>& Queries() {
  static const std::vector<Eigen::Vector3d> points = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1.6, 1.6);
    std::vector<Eigen::Vector3d> p(1 << 16);
    for (auto& q : p) q = {u(rng), u(rng), u(rng)};
    return p;
  }();
  return points;
}

void BM_ExactSignedDistance(benchmark::State& state) {
  const HpaRegion& region = Mh12Region();
  const auto& points = Queries();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(region.SignedDistance(points[k++ & (points.size() - 1)]));
  }
  state.counters["queries_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_FastSignedDistance(benchmark::State& state) {
  const FastRegionDistance fast(Mh12Region(), 0.005);
  const auto& points = Queries();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(fast.SignedDistance(points[k++ & (points.size() - 1)]));
  }
  state.counters["queries_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_BuildFastTables(benchmark::State& state) {
  const HpaRegion& region = Mh12Region();
  for (auto _ : state) benchmark::DoNotOptimize(FastRegionDistance(region, 0.005));
}

BENCHMARK(BM_ExactSignedDistance);
BENCHMARK(BM_FastSignedDistance);
BENCHMARK(BM_BuildFastTables)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace workcell::placement

BENCHMARK_MAIN();
