#pragma once

#include <array>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "workcell/robot/kinematics.h"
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

/// What an arm configuration hits: the moving body and the other body, empty when nothing.
struct ArmContact {
  std::string body;   ///< "link 3" (the body after joint 3)
  std::string other;  ///< an obstacle's name, or "workpiece"
  bool hit() const { return !body.empty(); }
};

/// FCL geometry of the robot's moving links and its tool against the scene's obstacles and
/// workpiece, for the execution check (not against the robot's base or footprint, not link
/// against link).
/// - URDF robots (Scene::link_meshes): link i is its collision meshes, posed by X_BJ[i].
/// - DH models: one capsule per link from RobotModel::links (radius, m) between consecutive
///   joint origins (link i from joint i's origin to joint i + 1's; the last to the flange F's
///   origin), a sphere where they coincide (a spherical wrist); no links, no bodies.
/// - The tool (Scene::tool.shape, posed in F by X_FS).
/// The tool end may touch the part it works on (the issue's `contact`, default 5 mm): against
/// the workpiece the tool and the last link's meshes leave out the slab within `contact` behind
/// the TCP along its z axis (z_T >= -contact; a box or cylinder with an axis along z_T is
/// shortened exactly, anything else is cut as triangles, a cylinder as its circumscribed
/// 32-gon), and a capsule is trimmed where it comes within `contact` + its radius of the TCP.
/// Poses of the base and the workpiece are fixed per instance. Not thread-safe: one per thread.
class ArmCollisionWorld {
 public:
  /// @param contact (m) >= 0: how far from the TCP the arm may touch the workpiece.
  ArmCollisionWorld(const Scene& scene, const Eigen::Isometry3d& X_WB,
                    const Eigen::Isometry3d& X_WP, double contact = 0.005);
  ~ArmCollisionWorld();
  ArmCollisionWorld(const ArmCollisionWorld&) = delete;
  ArmCollisionWorld& operator=(const ArmCollisionWorld&) = delete;

  /// Whether there is anything to check (link capsules or meshes or a tool shape, and
  /// obstacles or a workpiece mesh).
  bool empty() const;

  /// The first body pair in contact (the tool, then link meshes, then link capsules, each in
  /// chain order; obstacles in scene order, then the workpiece) with the arm at the frames
  /// ForwardKinematics left in `data` (X_BJ, X_BT). `model` is the scene's robot (the one the
  /// instance was built from: its link meshes are per joint).
  ArmContact Query(const robot::RobotModel& model, const robot::KinematicsData& data) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool has_links_ = false;
};

}  // namespace workcell::placement
