// Cost of one arm collision query (ArmCollisionWorld::Query, the execution check's inner test)
// in the weld_bracket cell: the MH12 as the DH table's capsules and as the URDF's collision
// meshes, with a 0.35 m torch, against the table, the fence and the bracket mesh.
//
//   build/bench/arm_collision_bench --benchmark_counters_tabular=true
//
// Joint vectors are uniform within the limits (fixed seed), cycled through a table of 1024;
// "hits" is the fraction of them in contact (a query ends at the first contact it finds).
#include <benchmark/benchmark.h>

#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "mesh_file.h"
#include "workcell/io/model_file.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/collision.h"
#include "workcell/robot/kinematics.h"

namespace workcell::placement {
namespace {

const std::string kUrdf = WORKCELL_SOURCE_DIR "/../shared/data/robots/motoman_mh12/urdf/mh12.urdf";

// weld_bracket with a torch; `urdf`: the URDF robot, its base link on the floor (the DH base
// frame is 0.45 m above it).
Scene Cell(bool urdf) {
  Scene scene = io::LoadScene(WORKCELL_SOURCE_DIR "/scenes/weld_bracket/scene.yaml");
  scene.tool.shape.kind = Shape::Kind::kCylinder;
  scene.tool.shape.radius = 0.02;
  scene.tool.shape.height = 0.35;
  scene.tool.X_FS.translation() = Eigen::Vector3d(0, 0, 0.175);
  if (urdf) {
    scene.robot = io::LoadRobotModel(kUrdf);
    scene.link_meshes = io::LoadLinkMeshes(scene.robot);
    scene.X_WB.translation().z() = 0.0;
  }
  scene.robot.X_FT = Eigen::Isometry3d::Identity();
  scene.robot.X_FT.translation() = Eigen::Vector3d(0, 0, 0.35);
  return scene;
}

std::vector<robot::KinematicsData> Frames(const robot::RobotModel& model) {
  std::mt19937_64 rng(1);
  std::vector<robot::KinematicsData> frames(1024);
  robot::JointVector q(6);
  for (robot::KinematicsData& data : frames) {
    for (int j = 0; j < 6; ++j) {
      std::uniform_real_distribution<double> u(model.joints[j].q_min, model.joints[j].q_max);
      q[j] = u(rng);
    }
    robot::ForwardKinematics(model, q, &data);
  }
  return frames;
}

void BM_ArmQuery(benchmark::State& state) {
  const bool urdf = state.range(0) == 1;
  if (urdf && !std::filesystem::exists(kUrdf)) {
    state.SkipWithError("../shared/data/robots is absent");
    return;
  }
  const Scene scene = Cell(urdf);
  const ArmCollisionWorld world(scene, scene.X_WB, scene.X_WP, scene.tool.contact);
  const std::vector<robot::KinematicsData> frames = Frames(scene.robot);
  std::size_t k = 0, hits = 0;
  for (auto _ : state) {
    const ArmContact contact = world.Query(scene.robot, frames[k++ & (frames.size() - 1)]);
    hits += contact.hit();
    benchmark::DoNotOptimize(contact);
  }
  state.SetLabel(urdf ? "MH12 URDF meshes" : "MH12 DH capsules");
  state.counters["queries_per_second"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["hits"] = static_cast<double>(hits) / static_cast<double>(state.iterations());
}

// Building the FCL bodies (the link meshes' bounding-volume trees among them): once per path
// set and thread in ExecutePaths.
void BM_ArmWorldBuild(benchmark::State& state) {
  const bool urdf = state.range(0) == 1;
  if (urdf && !std::filesystem::exists(kUrdf)) {
    state.SkipWithError("../shared/data/robots is absent");
    return;
  }
  const Scene scene = Cell(urdf);
  for (auto _ : state) {
    const ArmCollisionWorld world(scene, scene.X_WB, scene.X_WP, scene.tool.contact);
    benchmark::DoNotOptimize(world.empty());
  }
  state.SetLabel(urdf ? "MH12 URDF meshes" : "MH12 DH capsules");
}

BENCHMARK(BM_ArmQuery)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ArmWorldBuild)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace workcell::placement

BENCHMARK_MAIN();
