#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "workcell/hpa/hpa.h"
#include "workcell/placement/polyline.h"
#include "workcell/placement/process.h"
#include "workcell/placement/triangle_mesh.h"
#include "workcell/robot/robot_model.h"

namespace workcell::placement {

/// A simple solid or a mesh, posed in some frame.
struct Shape {
  enum class Kind { kNone, kBox, kCylinder, kMesh };
  Kind kind = Kind::kNone;
  Eigen::Vector3d box_size = Eigen::Vector3d::Zero();  ///< full edge lengths (m), box centred
  double radius = 0.0;                                 ///< cylinder about its z axis, centred
  double height = 0.0;
  /// The loaded mesh (kMesh), in the shape's frame (m): read once, by the scene loader.
  TriangleMesh mesh;
  /// Where the mesh came from (an absolute path), for messages and for writing the scene back.
  std::string mesh_file;
};

/// The scene's tool (`robot.tool`): its TCP is the robot model's X_FT (Scene::robot), the rest
/// is kept here for the execution check's collisions.
struct ToolSettings {
  bool given = false;  ///< the scene has `robot.tool` (else the model file's tool is the TCP)
  /// The tool's collision shape (kind kNone: none given), posed in the flange F by X_FS.
  Shape shape;
  Eigen::Isometry3d X_FS = Eigen::Isometry3d::Identity();
  /// Length of the tool's tip (m, from the TCP back along the shape) that may touch the
  /// workpiece: `contact` in millimetres, default 5.
  double contact = 0.005;
};

/// Lower and upper limits of the placement variables (m, rad); absent means fixed.
struct Bounds {
  std::optional<std::pair<double, double>> x, y, z, yaw;
};

/// The frame a body is posed in, and so what moves it: the world W (nothing), the part frame
/// P (the workpiece's pose) or the robot base B (the base's pose).
enum class Frame { kWorld, kWorkpiece, kRobot };
/// "world", "workpiece", "robot" (an obstacle's `attach`, world when absent).
std::string_view ToString(Frame frame);

/// An obstacle: a shape posed in the frame it is attached to (`attach`), X_AO: in W, in P (a
/// fixture, clamps, a riser: it moves with the part) or in B (a pedestal, a cabinet on the
/// robot's plate: it moves with the base).
struct Obstacle {
  std::string name;
  Shape shape;
  Frame attach = Frame::kWorld;
  Eigen::Isometry3d X_AO = Eigen::Isometry3d::Identity();
  /// Its pose in W with the part at X_WP and the base at X_WB.
  Eigen::Isometry3d PoseInWorld(const Eigen::Isometry3d& X_WP,
                                const Eigen::Isometry3d& X_WB) const {
    return attach == Frame::kWorkpiece ? X_WP * X_AO : attach == Frame::kRobot ? X_WB * X_AO : X_AO;
  }
};

/// The names a scene's bodies go by in allowed contacts and in reports: every obstacle's name,
/// and these three.
inline constexpr std::string_view kWorkpieceBody = "workpiece";
inline constexpr std::string_view kFootprintBody = "footprint";
/// The path points (they keep `clearance` from every obstacle, as the tool must reach them).
inline constexpr std::string_view kPathsBody = "paths";

/// The scene's HPA: computed with `options` (threshold taken from `threshold`), or read from
/// `file` (an hpa.json) when that is set.
struct SceneHpa {
  std::string file;  ///< absolute path, or empty
  double threshold = 0.5;
  hpa::HpaOptions options;
};

/// Which poses the placement search varies (`placement.vary`: a word, or a list of
/// `workpiece` and `base`).
enum class Vary {
  kWorkpiece,  ///< X_WP within workpiece.bounds
  kBase,       ///< X_WB within robot.bounds
  kBoth,
};
std::string_view ToString(Vary vary);                    ///< "workpiece" | "base" | "both"
std::optional<Vary> VaryFromString(std::string_view s);  ///< inverse

/// What the placement search optimises (`placement.objective`).
enum class Objective {
  kMaxMargin,        ///< the smallest path-point margin, maximised
  kMaxIndex,         ///< the smallest performance-map value along the paths, maximised
  kMinDisplacement,  ///< the distance from the scene's own poses, minimised
};
std::string_view ToString(
    Objective objective);  ///< "max_margin" | "max_index" | "min_displacement"
std::optional<Objective> ObjectiveFromString(std::string_view s);  ///< inverse

/// What `placement:` asks of the optimiser.
struct PlacementSettings {
  Vary vary = Vary::kWorkpiece;
  double margin = 0.0;     ///< m
  double clearance = 0.0;  ///< m
  /// When the scene names none (objective_given false), the command line's cell loader takes
  /// max_index where the paths give an orientation and the HPA has a performance map (the
  /// executed worst index, margin a constraint), else max_margin.
  Objective objective = Objective::kMaxMargin;
  bool objective_given = false;  ///< placement.objective was in the scene
  std::uint64_t seed = 1;        ///< seed of the search's global phase
};

/// A work cell as its scene file describes it (design notes), in SI units, every path resolved
/// relative to the scene file and made absolute.
struct Scene {
  std::string path;  ///< the scene file
  std::string model_path;
  /// robot.base_link, robot.tip_link (URDF; empty: the loader's defaults) and robot.package_path.
  std::string base_link, tip_link;
  std::vector<std::string> package_paths;
  /// The robot, its tool X_FT the scene's `robot.tool` when given, else the model file's.
  robot::RobotModel robot;
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  /// The robot's footprint (frame Foot) in B, posed by X_BFoot; for a URDF robot without
  /// robot.footprint, its base link's (first) collision mesh.
  Shape footprint;
  Eigen::Isometry3d X_BFoot = Eigen::Isometry3d::Identity();
  /// URDF robots: the collision meshes of the moving bodies (io::LoadLinkMeshes), one per joint:
  /// entry i holds the links rigidly attached after joint i merged, vertices in joint i's
  /// rotated frame (KinematicsData::X_BJ[i]), m. Empty for DH models (RobotModel::links gives
  /// their capsules). Read once, by the scene loader: placement reads no files.
  std::vector<TriangleMesh> link_meshes;
  /// robot.tool: its X_FT is already in `robot` (the HPA of the scene is its TCP's).
  ToolSettings tool;
  Bounds robot_bounds;
  SceneHpa hpa;
  Shape workpiece_mesh;  ///< kind kNone when the scene names no mesh
  std::vector<std::string> path_files;
  std::vector<Polyline> paths;  ///< in the part frame P
  /// The scene's `process:` block (defaults of every path).
  ProcessSettings process;
  /// One per entry of `paths`: `process:` with its path entry's overrides.
  std::vector<ProcessSettings> path_process;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Bounds workpiece_bounds;
  std::vector<Obstacle> obstacles;
  /// workpiece.support: the index in `obstacles` of the body the part rests on, or -1. The part's
  /// lowest points lie on its top face (the part's z follows from it) and its footprint within
  /// the face, `support_inset` (m) from its edge (placement/support.h).
  int support = -1;
  double support_inset = 0.0;
  /// allowed_contacts: pairs of body names (obstacles, kWorkpieceBody, kFootprintBody,
  /// kPathsBody) that may touch, besides a body and what it is attached to and the part and its
  /// support.
  std::vector<std::pair<std::string, std::string>> allowed_contacts;
  PlacementSettings placement;

  /// Whether the pair of bodies named a and b (either order) may touch: listed in
  /// allowed_contacts, or the workpiece and its support.
  bool ContactAllowed(std::string_view a, std::string_view b) const;
};

}  // namespace workcell::placement
