#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "workcell/placement/triangle_mesh.h"
#include "workcell/robot/robot_model.h"

namespace workcell::io {

/// The largest mesh file read (bytes): 64 MiB, about 1.3 million triangles of binary STL (assimp
/// takes some 600 bytes and 10 us a triangle to read one). A CAD part for a cell is simplified to
/// far fewer; the collision and figure code is built for tens of thousands.
inline constexpr std::uintmax_t kMaxMeshFileBytes = 64ull << 20;

/// Reads every triangle of a mesh file through assimp (OBJ, STL ASCII and binary, COLLADA, PLY,
/// ...), node transforms applied, lengths multiplied by `length_scale`. Line and point elements
/// are ignored. COLLADA files keep their <unit> (assimp applies it, so give them scale 1) and
/// their <up_axis> is honoured as ROS does: Y_UP and X_UP files are turned to Z-up.
/// @throws InputError naming the file for a missing or unreadable file, one larger than
///         kMaxMeshFileBytes (before it is read), bytes that are no mesh (assimp may return an
///         empty scene without an error), or a mesh without triangles.
placement::TriangleMesh LoadMesh(const std::string& path, double length_scale);

/// The collision meshes of a robot's moving bodies (RobotModel::link_meshes, a URDF's), loaded
/// for the arm's collision check: entry i merges the meshes of link_meshes[i] into one mesh with
/// each file's URDF scale and pose X_LM applied, so its vertices are in joint i's rotated frame
/// (KinematicsData::X_BJ[i]), metres. Each file is read once however many links name it. Empty
/// when the model has no link meshes (DH models); an entry with no meshes stays empty.
/// `kind` names the meshes in messages ("collision", or "visual" for a model whose link_meshes
/// are its visual ones).
/// @throws InputError naming the file, the kind and the joint, as LoadMesh does.
std::vector<placement::TriangleMesh> LoadLinkMeshes(const robot::RobotModel& model,
                                                    const std::string& kind = "collision");

}  // namespace workcell::io
