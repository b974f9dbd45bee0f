#pragma once

#include <string>

#include "workcell/placement/scene.h"

namespace workcell::io {

/// Reads a scene file: units, robot (model, base, footprint, bounds), hpa, workpiece (mesh,
/// paths, pose, bounds), obstacles and placement. Loads the robot model, every path file and
/// every mesh (each once).
/// @throws InputError naming the file, the line and key, what was expected and what was found,
///         for unknown keys, wrong types, non-finite numbers, missing files, bounds with
///         min > max, and whatever the model, path and mesh loaders reject.
placement::Scene LoadScene(const std::string& path);

}  // namespace workcell::io
