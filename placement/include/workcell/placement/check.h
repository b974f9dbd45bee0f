#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "workcell/hpa/tool_cone.h"
#include "workcell/placement/collision.h"
#include "workcell/placement/execution.h"
#include "workcell/placement/polyline.h"
#include "workcell/placement/profile_set.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"

namespace workcell::placement {

/// The revolved region of a profile set for the scene's robot (joint 1's limits), in H.
HpaRegion SceneRegion(const Scene& scene, const HpaProfileSet& profiles);

/// X_WH = X_WB X_BH: where the scene puts the HPA frame H (hpa::HpaFrame) of its robot.
Eigen::Isometry3d SceneHpaPose(const Scene& scene);

/// The process HPA cone (in H) that holds every path's required tool axis, from the scene's
/// `process:` block and the paths' overrides (`check --process-hpa`): each path's tool_axis a
/// fixed direction in P (no per-point axes, not `normal`) that lies along joint 1's axis once
/// mapped into H at the scene's poses, with H's z axis along W's, so that no pose the
/// placement search can reach (x, y, z and yaw of the part or the base) moves it; all paths
/// pointing the same way. The tilt is the largest over the paths of tilt + |travel_angle| (the
/// travel angle leans the axis by that much within the cone), < 90 deg.
/// @throws InputError naming the path (or the scene) and the reason when there is no such cone.
hpa::ToolCone ProcessCone(const Scene& scene);

/// One checked path point.
struct CheckedPoint {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< in the world (m)
  Eigen::Vector3d p_H = Eigen::Vector3d::Zero();  ///< in the HPA frame H (= B for DH models), m
  double r = 0.0, z = 0.0;  ///< HPA plane coordinates: cylindrical r and z in H (m)
  bool inside = false;
  double margin = 0.0;  ///< signed distance into the region (m, positive inside)
};

struct CheckedPath {
  std::string name;
  std::vector<CheckedPoint> points;
  int outside = 0;
  double worst_margin = 0.0;
};

/// A path point closer than the clearance to an obstacle.
struct PointContact {
  std::string path;       ///< the path's name
  int point = 0;          ///< 1-based, along the densified path
  std::string obstacle;   ///< the obstacle's name
  double distance = 0.0;  ///< signed (m, negative inside)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
};

/// The collisions of a scene at its poses as given (`workcell check`).
struct CollisionCheck {
  double clearance = 0.0;  ///< placement.clearance (m)
  /// Body pairs closer than the clearance (CollisionWorld::Violations), nearest first.
  std::vector<Clearance> pairs;
  /// Path points closer than the clearance to an obstacle, in path order.
  std::vector<PointContact> points;
  /// With workpiece.support: its name, the height of the part's lowest point above its top face
  /// (m; 0 when it rests on it, negative when it sinks in) and how far its footprint lies inside
  /// the face's edge (m, >= support_inset when it stands on it).
  std::string support;
  double support_gap = 0.0;
  double footprint_inside = 0.0;
  double support_inset = 0.0;
  /// Whether the part rests on its support: |gap| within 0.1 mm and the footprint inset.
  bool rests = true;
  /// Nothing closer than the clearance and the part on its support.
  bool ok() const { return pairs.empty() && points.empty() && rests; }
};

/// Checks the scene's bodies, path points (densified at `spacing`) and support at its own poses.
CollisionCheck CheckCollisions(const Scene& scene, double spacing);

/// The part's lowest point may lie this far from its support's top face and still rest (m).
inline constexpr double kRestTolerance = 1e-4;

/// What `workcell check` reports.
struct CheckResult {
  std::string scene;
  bool inside = true;
  int points = 0;
  int outside = 0;
  double worst_margin = 0.0;
  double spacing = 0.0;  ///< densification spacing used (m)
  std::vector<CheckedPath> paths;
  /// The execution check (ExecutePaths at the same spacing, paths in the same order), when it ran.
  std::optional<ExecutionResult> execution;
  /// Why it did not run, when it was asked for ("no orientation given", "--no-execution");
  /// empty otherwise.
  std::string execution_skipped;
  /// The collision check of the scene as given (CheckCollisions).
  std::optional<CollisionCheck> collisions;
};

/// Densifies each path (at most `spacing` between points, vertices kept), maps its points
/// p_W = X_WP p_P, p_H = X_WH^-1 p_W, and classifies them against the region (given in H).
CheckResult CheckPaths(const HpaRegion& region, const Eigen::Isometry3d& X_WH,
                       const Eigen::Isometry3d& X_WP, const std::vector<Polyline>& paths,
                       double spacing);

}  // namespace workcell::placement
