#pragma once

#include <string>

#include "workcell/placement/optimizer.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"

namespace workcell::io {

/// Writes the placed cell as a binary glTF (obstacles, footprint, workpiece and the revolved HPA
/// region as meshes, each path as a line coloured by margin, the robot at the first executed
/// point, in world coordinates under a root turning Z-up to glTF's Y-up) through assimp's
/// exporter; each path's node gets its colour scale (the margins at red, yellow and green, m)
/// and its worst margin in its glTF `extras`, and the scene its units and frame.
/// @throws InputError if the file cannot be written (naming it, and "no space left" when the
/// disk is full).
void ExportPlacedCell(const placement::Scene& scene, const placement::PlacementResult& result,
                      const placement::HpaRegion& region, const std::string& path);

}  // namespace workcell::io
