#pragma once

#include <string>

#include "workcell/placement/optimizer.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"

namespace workcell::placement {

/// placement.json (design schema; lengths in m, rpy in deg), with the status, the variables
/// searched and, when infeasible, which constraint was violated by how much.
std::string PlacementJson(const PlacementResult& result, const std::string& scene_name);

/// The input scene file with the placed poses (workpiece.pose, robot.base) written in the file's
/// own units, and every relative path rewritten so that the file loads from `out_dir`.
/// @throws InputError if the scene file cannot be read.
std::string PlacedSceneYaml(const Scene& scene, const PlacementResult& result,
                            const std::string& out_dir);

/// place.svg: a top view of the placed cell (obstacles, footprint, workpiece, the reachable
/// sectors of the HPA, path points) and the (r, z) side view with the profiles and the points.
std::string PlaceSvg(const Scene& scene, const PlacementResult& result, const HpaRegion& region);

/// Writes the placed cell as a binary glTF (obstacles, footprint, workpiece and the revolved HPA
/// region as meshes, in world coordinates) through assimp's exporter.
/// @throws InputError if the file cannot be written.
void ExportPlacedCell(const Scene& scene, const PlacementResult& result, const HpaRegion& region,
                      const std::string& path);

}  // namespace workcell::placement
