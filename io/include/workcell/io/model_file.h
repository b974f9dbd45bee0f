#pragma once

#include <string>
#include <vector>

#include "workcell/robot/robot_model.h"

namespace workcell::io {

/// How a robot model file is read. Only URDF models use these; see LoadRobotModel.
struct ModelLoadOptions {
  /// URDF: the link whose frame becomes the base frame B; empty: the root link.
  std::string base_link;
  /// URDF: the link whose frame becomes the flange F; empty: the leaf below the base reached
  /// through the most revolute joints.
  std::string tip_link;
  /// URDF: folders searched for `package://NAME/...` packages after the URDF's own ancestors
  /// and before ROS_PACKAGE_PATH (each a package folder, or a folder holding packages).
  std::vector<std::string> package_paths;
};

/// Reads a robot model file, by its extension: `.urdf` (any case) goes to LoadUrdfModel
/// (urdf_file.h), anything else is a YAML model file (schema in the design notes): `name`,
/// `units`, `convention` (`modified_dh` | `standard_dh`), `joints` (a, alpha, d, offset, min, max
/// per row), optional `tool` pose and `links` capsules. Lengths and angles are converted to SI
/// here, once. Units default to metres and degrees when the file says nothing.
/// @throws InputError naming the file, the key and line, what was expected and what was found,
///         for a missing or unreadable file, bad YAML, a missing or unknown key, a wrong type,
///         a non-finite number, min > max, an unknown unit or convention; for a YAML model given
///         options.base_link or options.tip_link (they only apply to URDFs); and every error
///         LoadUrdfModel lists for a URDF.
robot::RobotModel LoadRobotModel(const std::string& path, const ModelLoadOptions& options = {});

}  // namespace workcell::io
