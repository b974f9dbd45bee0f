#include "cell.h"

#include "workcell/common/input_error.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/scene_file.h"
#include "workcell/placement/check.h"

namespace workcell::cli {
namespace {

// The scene's HPA profile set: read from its hpa.file, or computed with its settings. Computing
// takes about 0.1 s for 2,000,000 samples, so nothing is cached.
placement::HpaProfileSet SceneProfiles(const placement::Scene& scene,
                                       const hpa::ProgressCallback& progress) {
  if (!scene.hpa.file.empty()) {
    // Matched by kinematics and tool, not by name: a DH table and a URDF of one robot (named
    // differently) share an HPA; a renamed copy of another robot does not.
    const hpa::HpaResult saved = io::ReadHpaJson(scene.hpa.file);
    const hpa::ChainRecord robot = hpa::RecordChain(scene.robot);
    if (saved.chain.hash != robot.hash) {
      const std::vector<std::string> differences = hpa::ChainDifferences(robot, saved.chain);
      // Equal within twice the rounding but hashed apart: a value on a rounding boundary.
      if (!differences.empty()) {
        std::string what;
        for (const std::string& d : differences) what += "\n  " + d;
        throw InputError(scene.path + ": hpa.file: " + scene.hpa.file + " was computed for " +
                         "another chain or tool ('" + saved.robot + "', chain " +
                         saved.chain.hash + "; the scene's robot '" + scene.robot.name +
                         "' is " + robot.hash + "); here = the scene's robot, there = the " +
                         "file:" + what + "\ncompute the HPA for this robot (workcell hpa " +
                         scene.model_path + ")");
      }
    }
    return io::ReadHpaProfile(saved, scene.hpa.file, scene.hpa.threshold);
  }
  const hpa::HpaResult result = hpa::ComputeHpa(scene.robot, scene.hpa.options, progress);
  return placement::ProfileSetFromResult(result, scene.hpa.threshold);
}

}  // namespace

Cell LoadCell(const std::string& scene_path, const hpa::ProgressCallback& progress) {
  placement::Scene scene = io::LoadScene(scene_path);
  placement::HpaProfileSet profiles = SceneProfiles(scene, progress);
  placement::HpaRegion region = placement::SceneRegion(scene, profiles);
  return Cell{std::move(scene), std::move(profiles), std::move(region)};
}

}  // namespace workcell::cli
