#pragma once

#include <string>

#include "workcell/placement/triangle_mesh.h"

namespace workcell::io {

/// Reads every triangle of a mesh file through assimp (OBJ, STL ASCII and binary, COLLADA, PLY,
/// ...), node transforms applied, lengths multiplied by `length_scale`. Line and point elements
/// are ignored. COLLADA files keep their <unit> (assimp applies it, so give them scale 1) and
/// their <up_axis> is honoured as ROS does: Y_UP and X_UP files are turned to Z-up.
/// @throws InputError naming the file for a missing or unreadable file, bytes that are no mesh
///         (assimp may return an empty scene without an error), or a mesh without triangles.
placement::TriangleMesh LoadMesh(const std::string& path, double length_scale);

}  // namespace workcell::io
