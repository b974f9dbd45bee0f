#pragma once

#include <string>

#include "workcell/placement/optimizer.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"

namespace workcell::io {

/// Writes the placed cell as a binary glTF (obstacles, footprint, workpiece and the revolved HPA
/// region as meshes, in world coordinates) through assimp's exporter.
/// @throws InputError if the file cannot be written.
void ExportPlacedCell(const placement::Scene& scene, const placement::PlacementResult& result,
                      const placement::HpaRegion& region, const std::string& path);

}  // namespace workcell::io
