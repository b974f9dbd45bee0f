#pragma once

// Private helpers of the mesh and path loaders.
#include <assimp/matrix4x4.h>

#include <Eigen/Core>
#include <assimp/Importer.hpp>
#include <string>

namespace workcell::io::internal {

/// The extension of `path`, lower-cased, with its dot (".obj").
std::string LowerExtension(const std::string& path);

/// Throws InputError unless `path` names a readable regular file. `what` names the kind of file
/// in the message ("mesh file", "path file"). Checked before any library sees the file: dxflib
/// loops forever on a directory, and assimp's messages do not say which case it is.
void CheckReadableFile(const std::string& path, const std::string& what);

/// Whether `path` names a regular file (following links), without throwing whatever the name
/// (std::filesystem's throwing calls raise on a name too long for the system); when not, `why`
/// says so: "no such file", "not a regular file" or the system's reason ("File name too long").
bool IsRegularFile(const std::string& path, std::string* why);

/// "(.obj, .stl, ... and N more)": the common formats assimp reads here, for error messages.
std::string AssimpFormats(const Assimp::Importer& importer);

/// An assimp matrix (row-major) as Eigen's.
Eigen::Matrix4d ToEigen(const aiMatrix4x4& m);

}  // namespace workcell::io::internal
