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
    placement::HpaProfileSet set = io::ReadHpaProfile(scene.hpa.file, scene.hpa.threshold);
    if (set.robot != scene.robot.name) {
      throw InputError(scene.path + ": hpa.file: " + scene.hpa.file + " was computed for '" +
                       set.robot + "', the scene's robot is '" + scene.robot.name + "'");
    }
    return set;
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
