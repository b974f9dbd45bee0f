#pragma once

#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "workcell/placement/scene.h"

namespace workcell::placement {

/// The least distance between the bodies of a cell that must not touch, and which pair it is.
struct Clearance {
  /// Least distance (m) over the checked pairs: positive when all are apart; when a pair
  /// overlaps, minus its penetration depth as FCL estimates it (at least 1 mm).
  double distance = 0.0;
  std::string pair;  ///< "workpiece/table", "footprint/fence", "workpiece/footprint"
};

/// FCL geometry of a scene: obstacles (boxes, cylinders, meshes), the workpiece mesh and the
/// robot footprint (primitive or mesh), built once; poses of the workpiece and the robot base
/// vary per query. Pairs checked: workpiece-obstacle, footprint-obstacle, workpiece-footprint.
/// A query is const but not thread-safe (FCL objects carry their transforms): one per thread.
class CollisionWorld {
 public:
  /// Builds FCL geometry from the scene's shapes (meshes already loaded by io::LoadScene).
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Least distance with the workpiece at X_WP and the robot base at X_WB. Mesh pairs are
  /// tested for overlap first (FCL's distance returns 0 or -1 for overlapping meshes).
  Clearance Query(const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WB) const;

  /// Whether the scene has anything to collide (a workpiece mesh or footprint, and obstacles).
  bool empty() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace workcell::placement
