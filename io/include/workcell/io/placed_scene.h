#pragma once

#include <string>

#include "workcell/placement/optimizer.h"
#include "workcell/placement/scene.h"

namespace workcell::io {

/// The input scene file with the placed poses (workpiece.pose, robot.base) written in the file's
/// own units, and every relative path rewritten so that the file loads from `out_dir`.
/// @throws InputError if the scene file cannot be read.
std::string PlacedSceneYaml(const placement::Scene& scene, const placement::PlacementResult& result,
                            const std::string& out_dir);

}  // namespace workcell::io
