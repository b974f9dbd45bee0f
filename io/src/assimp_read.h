#pragma once

// assimp's ReadFile behind the mesh and path loaders, after the checks that keep assimp 5.2
// (Debian 12's libassimp 5.2.5) from reading inputs on which it writes outside its buffers.
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <string>

namespace workcell::io::internal {

/// importer.ReadFile(path, flags), or nullptr with importer.GetErrorString() as ReadFile gives,
/// once `path` (whose extension the importer supports) has passed two checks:
/// - An extension that several of assimp's readers claim (.gltf, .glb: glTF 1 and 2; .xml:
///   Irrlicht and COLLADA) must be recognised by one of them. Otherwise assimp would hand the
///   bytes to the first reader of any format that recognises them, the OBJ reader among them.
/// - An OBJ file must have no line element ('l') with fewer than 2 vertices
///   (CheckObjLineElements).
/// @throws InputError naming the file, and for OBJ the line, when a check fails.
const aiScene* ReadAssimpScene(Assimp::Importer& importer, const std::string& path,
                               unsigned int flags);

/// Throws InputError naming `path` and the line of the first OBJ line element ('l') with fewer
/// than 2 vertex references. assimp 5.2's ObjFileImporter::createVertexArray reserves no vertex
/// for a line of one vertex but stores one, so that a later line of 3 or more vertices writes
/// its copy of a middle vertex past the end of the mesh's vertex array (heap corruption, seen
/// by the OBJ fuzzer). Statements are split as assimp's IOStreamBuffer::getNextDataLine splits
/// them ('\' before a line end continues the statement after the next newline); a vertex
/// reference is a blank-separated token that does not start with '/', of which assimp's
/// getFace stores at least one or fails. @throws InputError when the file cannot be read.
void CheckObjLineElements(const std::string& path);

}  // namespace workcell::io::internal
