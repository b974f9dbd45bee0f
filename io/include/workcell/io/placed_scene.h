#pragma once

#include <string>

#include "workcell/io/run_settings.h"
#include "workcell/placement/optimizer.h"
#include "workcell/placement/scene.h"

namespace workcell::io {

/// The input scene file with the placed poses (workpiece.pose, robot.base) written in the file's
/// own units, and every relative path rewritten so that the file loads from `out_dir`. The
/// `settings` given on the command line are written into their keys (lengths in the file's
/// unit) and named in the header comment, so that the placed scene reproduces the run.
/// @throws InputError if the scene file cannot be read.
std::string PlacedSceneYaml(const placement::Scene& scene, const placement::PlacementResult& result,
                            const std::string& out_dir, const RunSettings& settings = {});

}  // namespace workcell::io
