#pragma once

#include <string>

#include "workcell/hpa/hpa.h"
#include "workcell/placement/profile_set.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"

namespace workcell::cli {

/// What `check` and `place` start from: the scene, its HPA profile set and the revolved region.
struct Cell {
  placement::Scene scene;
  placement::HpaProfileSet profiles;
  placement::HpaRegion region;  ///< in the HPA frame H of the scene's robot
};

/// Loads the scene, reads its hpa.file (matched to the scene's robot) or computes its HPA
/// (`progress` reports the sampling), and builds the region. @throws InputError.
Cell LoadCell(const std::string& scene_path, const hpa::ProgressCallback& progress);

}  // namespace workcell::cli
