#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace workcell::io {

/// Finds ROS package folders for the `package://` URIs of one URDF's meshes, remembering what it
/// found (a URDF names the same package for every link). Search order and URI forms as in
/// ResolveMeshUri below.
class PackageResolver {
 public:
  /// `urdf_path`: the URDF file (its folder anchors relative names and the ancestor search);
  /// `package_paths`: folders searched after the ancestors, before ROS_PACKAGE_PATH (each may be
  /// colon-separated).
  PackageResolver(const std::string& urdf_path, std::vector<std::string> package_paths);

  /// ResolveMeshUri for this resolver's URDF and package paths.
  std::optional<std::string> Resolve(const std::string& uri, std::string* why = nullptr);

 private:
  std::optional<std::filesystem::path> Find(const std::string& name);
  std::optional<std::filesystem::path> Search(const std::string& name) const;

  std::filesystem::path urdf_dir_;
  std::vector<std::string> package_paths_;
  std::map<std::string, std::optional<std::filesystem::path>> cache_;
};

/// Resolves a URDF mesh filename to an absolute, normalised path of an existing file:
/// - `package://NAME/rest`: NAME's package folder is the first folder holding a package.xml
///   whose <name> is NAME (or that is itself named NAME) found (1) among the URDF's ancestor
///   folders and their children, (2) in `package_paths`, (3) in ROS_PACKAGE_PATH (colon-
///   separated); in (2) and (3) each entry is searched with its subfolders, three levels deep,
///   not descending into other packages;
/// - `file://PATH` and plain filenames: PATH itself, relative to the URDF's folder unless
///   absolute.
/// @return the path, or std::nullopt with `*why` (when not null) saying what went wrong: an
///         unknown package (and where it was looked for), an unsupported scheme, or the file the
///         URI resolves to not existing.
std::optional<std::string> ResolveMeshUri(const std::string& uri, const std::string& urdf_path,
                                          const std::vector<std::string>& package_paths,
                                          std::string* why = nullptr);

}  // namespace workcell::io
