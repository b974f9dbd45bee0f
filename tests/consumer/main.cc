// A program outside the workcell build: it finds the installed package (find_package(workcell))
// and uses each library through its installed headers only, so that it links every library and
// every dependency the package promises. Exit 0 when every check holds, 1 otherwise.
//
// usage: workcell_consumer REPO_DIR WORK_DIR   (models and scenes are read from REPO_DIR)
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <exception>
#include <filesystem>
#include <iostream>
#include <string>

#include "workcell/cell/cell.h"
#include "workcell/cell/check_job.h"
#include "workcell/common/number_format.h"
#include "workcell/hpa/hpa.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/hpa_outputs.h"
#include "workcell/io/model_file.h"
#include "workcell/io/output_files.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/check.h"
#include "workcell/placement/collision.h"
#include "workcell/placement/optimizer.h"
#include "workcell/placement/profile_set.h"
#include "workcell/placement/region.h"
#include "workcell/robot/robot_model.h"

namespace {

namespace fs = std::filesystem;
using namespace workcell;

int failures = 0;

void Expect(bool ok, const std::string& what) {
  if (!ok) {
    std::cerr << "workcell_consumer: FAILED: " << what << "\n";
    ++failures;
  }
}

// Small and quick: 20,000 samples on 5 cm cells.
hpa::HpaOptions SmallHpa(hpa::HpaOptions options) {
  options.samples = 20000;
  options.cell = 0.05;
  options.lists = 20;
  options.threads = 2;
  return options;
}

// The deepest point of an (r, z) lattice over the region's meridian plane at azimuth 0.
double DeepestMargin(const placement::HpaRegion& region) {
  double deepest = -1e9;
  for (double r = 0.0; r <= 1.5; r += 0.01) {
    for (double z = -1.5; z <= 1.5; z += 0.01) {
      deepest = std::max(deepest, region.SignedDistance(Eigen::Vector3d(r, 0.0, z)));
    }
  }
  return deepest;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: workcell_consumer REPO_DIR WORK_DIR\n";
    return 2;
  }
  const fs::path repo = argv[1];
  const fs::path work = argv[2];
  try {
    // robot, io (yaml-cpp): a model file.
    const robot::RobotModel puma = io::LoadRobotModel((repo / "models/puma560.yaml").string());
    Expect(puma.num_joints() == 6, "puma560.yaml gives 6 joints");

    // hpa (Threads): one threshold's profile.
    hpa::HpaOptions options = SmallHpa({});
    options.thresholds = {0.5};
    const hpa::HpaResult result = hpa::ComputeHpa(puma, options);
    const hpa::HpaProfile& profile = result.profiles.at(0);
    Expect(result.index_max > 0.0, "index_max > 0");
    Expect(!profile.empty() && profile.area_m2 > 0.0, "a non-empty HPA at h = 0.5");

    // placement: the revolved region.
    const placement::HpaProfileSet set = placement::ProfileSetFromResult(result, 0.5);
    const placement::HpaRegion region(set.front, set.back, puma.joints[0].q_min,
                                      puma.joints[0].q_max);
    Expect(region.max_r() > 0.1 && region.max_r() < 1.0, "the region's reach is within the arm's");
    Expect(!region.Contains(Eigen::Vector3d(5.0, 0.0, 0.0)), "a point 5 m away is outside");
    const double deepest = DeepestMargin(region);
    Expect(deepest > 0.05, "some point lies at least 5 cm inside the region");

    // io (nlohmann_json): hpa.json and the performance map it names, written and read back.
    io::OutputSet outputs((work / "hpa").string());
    io::WriteHpaOutputs(result, &outputs);
    outputs.Commit();
    const fs::path dir = outputs.dir();
    const placement::HpaProfileSet read = io::ReadHpaProfile((dir / "hpa.json").string(), 0.5);
    Expect(read.robot == puma.name, "hpa.json names the robot");
    Expect(read.front.size() == set.front.size() && read.back.size() == set.back.size(),
           "hpa.json gives back the same loops");
    Expect(read.grid.has_value(), "hpa.json gives back the performance map");

    // io (yaml-cpp, assimp, dxflib): a scene with OBJ, DXF and CSV paths and an OBJ mesh;
    // placement (FCL, NLopt): its check, clearance and a short placement search.
    const placement::Scene scene =
        io::LoadScene((repo / "scenes/weld_bracket/scene.yaml").string());
    Expect(scene.paths.size() >= 3, "the scene's paths are loaded");
    Expect(!scene.workpiece_mesh.mesh.triangles.empty(), "the scene's mesh is loaded");
    hpa::HpaOptions scene_options = SmallHpa(scene.hpa.options);
    const hpa::HpaResult mh12 = hpa::ComputeHpa(scene.robot, scene_options);
    const placement::HpaProfileSet profiles =
        placement::ProfileSetFromResult(mh12, scene.hpa.threshold);
    const placement::HpaRegion scene_region = placement::SceneRegion(scene, profiles);
    const placement::CheckResult check = placement::CheckPaths(
        scene_region, placement::SceneHpaPose(scene), scene.X_WP, scene.paths, 0.025);
    Expect(check.points > 0, "the check classifies the path points");

    const placement::CollisionWorld world(scene);
    const placement::Clearance clearance = world.Query(scene.X_WP, scene.X_WB);
    Expect(std::isfinite(clearance.distance) && !clearance.pair.empty(), "FCL gives a clearance");

    placement::PlacementOptions search;
    search.global_samples = 16;
    search.starts = 1;
    search.local_evaluations = 20;
    const placement::PlacementResult placed =
        placement::OptimizePlacement(scene, scene_region, profiles, search);
    Expect(placed.evaluations > 0, "the placement search evaluates");

    // The cell library: the tutorial's cell loaded (its HPA computed) and checked as given.
    cell::CellOverrides fewer;
    fewer.values[io::kHpaSamples.Name()] = 200000;
    const cell::Cell first = cell::LoadCell((repo / "scenes/first_cell/scene.yaml").string(), fewer,
                                            /*with_placement=*/false);
    cell::CheckOptions check_options;
    check_options.execute = false;
    const placement::CheckResult first_check = cell::Check(first, check_options);
    Expect(first_check.points > 0 && first_check.collisions.has_value(),
           "the cell library checks a cell");

    std::cout << "workcell_consumer: puma560 HPA " << FormatFixed(profile.area_m2, 3) << " m^2 ("
              << profile.loops.size() << " loop(s)), deepest " << FormatFixed(deepest, 3)
              << " m; weld_bracket: " << check.points << " points, " << check.outside
              << " outside, clearance " << FormatFixed(clearance.distance, 3) << " m ("
              << clearance.pair << "), " << placed.BriefReport() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "workcell_consumer: " << e.what() << "\n";
    return 1;
  }
  return failures == 0 ? 0 : 1;
}
