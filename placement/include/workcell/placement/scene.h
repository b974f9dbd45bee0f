#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "workcell/hpa/hpa.h"
#include "workcell/hpa/robot_model.h"
#include "workcell/hpa/robot_model_loader.h"
#include "workcell/placement/paths.h"

namespace workcell::placement {

/// A simple solid or a mesh, posed in some frame.
struct Shape {
  enum class Kind { kNone, kBox, kCylinder, kMesh };
  Kind kind = Kind::kNone;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full edge lengths (m), box centred
  double radius = 0.0;                                 ///< cylinder about its z axis, centred
  double height = 0.0;
  std::string mesh;  ///< absolute path of the mesh file
  double mesh_scale = 1.0;  ///< file units to metres
};

/// Lower and upper limits of the placement variables (m, rad); absent means fixed.
struct Bounds {
  std::optional<std::pair<double, double>> x, y, z, yaw;
};

/// An obstacle: a shape posed in the world, X_WO.
struct Obstacle {
  std::string name;
  Shape shape;
  Eigen::Isometry3d X_WO = Eigen::Isometry3d::Identity();
};

/// The scene's HPA: computed with `options` (threshold taken from `threshold`), or read from
/// `file` (an hpa.json) when that is set.
struct SceneHpa {
  std::string file;  ///< absolute path, or empty
  double threshold = 0.5;
  hpa::HpaOptions options;
};

/// What `placement:` asks of the optimiser.
struct PlacementSettings {
  std::string vary = "workpiece";  ///< workpiece | base | both
  double margin = 0.0;             ///< m
  double clearance = 0.0;          ///< m
  std::string objective = "max_margin";  ///< max_margin | max_index | min_displacement
  std::uint64_t seed = 1;  ///< seed of the search's global phase
};

/// A work cell as its scene file describes it (design notes), in SI units, every path resolved
/// relative to the scene file and made absolute.
struct Scene {
  std::string path;  ///< the scene file
  std::string model_path;
  hpa::ModelLoadOptions model_options;  ///< robot.base_link, tip_link, package_path (URDF)
  hpa::RobotModel robot;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  /// In B, posed by X_BF; for a URDF robot without robot.footprint, its base link's (first)
  /// collision mesh.
  Shape footprint;
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();
  Bounds robot_bounds;
  SceneHpa hpa;
  Shape workpiece_mesh;  ///< kind kNone when the scene names no mesh
  std::vector<std::string> path_files;
  std::vector<Polyline> paths;  ///< in the part frame P
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Bounds workpiece_bounds;
  std::vector<Obstacle> obstacles;
  PlacementSettings placement;
};

/// Reads a scene file: units, robot (model, base, footprint, bounds), hpa, workpiece (mesh,
/// paths, pose, bounds), obstacles and placement. Loads the robot model and every path file.
/// @throws InputError naming the file, the line and key, what was expected and what was found,
///         for unknown keys, wrong types, non-finite numbers, missing files, bounds with
///         min > max, and whatever the model and path loaders reject.
Scene LoadScene(const std::string& path);

}  // namespace workcell::placement
