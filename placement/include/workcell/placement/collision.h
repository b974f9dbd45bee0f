#pragma once

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "workcell/placement/scene.h"
#include "workcell/robot/kinematics.h"

namespace workcell::placement {

/// A distance this much short of the clearance still keeps it (m): the placement search's
/// feasibility tolerance, so that `check` of a placed cell agrees with `place`.
inline constexpr double kClearanceTolerance = 1e-6;

/// The least distance between the bodies of a cell that must not touch, and which pair it is.
struct Clearance {
  /// Least distance (m) over the checked pairs: positive when all are apart; when a pair
  /// overlaps, minus its penetration depth as FCL estimates it (at least 1 mm). Infinite when
  /// there is no pair.
  double distance = 0.0;
  std::string pair;  ///< "workpiece/table", "footprint/fence", "paths/screen"
  /// For a path point against an obstacle: the point's index in the points queried, else -1.
  int point = -1;
};

/// FCL geometry of a scene, built once: the obstacles (boxes, cylinders, meshes; each in the
/// frame it is attached to), the workpiece (in P) and the robot footprint (in B); the poses of
/// the workpiece and the base vary per query.
///
/// Pairs checked: every two bodies except a body and what it is attached to, and the contacts
/// the scene allows (Scene::ContactAllowed: allowed_contacts, the part and its support). Two
/// obstacles in the same frame (the cell's own furniture, which may touch: a column on its base
/// plate) are checked for overlap only: FCL's penetration depth over 1 mm for two primitives,
/// any crossing where a mesh is involved; never against the clearance, never in Query. A pair is
/// *moving* when placement.vary moves one of its frames and not the other frame with it (P with
/// `workpiece`, B with `base`, W never), else *fixed*: the search can change only the moving pairs;
/// the fixed ones are checked once, before it. Path points (in P) are checked against every
/// obstacle but the allowed ones (a pair
/// `[paths, NAME]`): a point's distance to a box or cylinder is exact and signed (negative
/// inside); to a mesh it is the distance to its triangles (0 on them; a point inside a closed
/// mesh is not seen).
/// A support of adjustable height is its riser, and a footprint on an adjustable pedestal the
/// pedestal, at each query's poses (support.h). The world keeps a pointer to `scene`, which
/// must outlive it.
/// A query is const but not thread-safe (FCL objects carry their transforms): one per thread.
class CollisionWorld {
 public:
  /// Builds FCL geometry from the scene's shapes (meshes already loaded by io::LoadScene).
  explicit CollisionWorld(const Scene& scene);
  ~CollisionWorld();
  CollisionWorld(const CollisionWorld&) = delete;
  CollisionWorld& operator=(const CollisionWorld&) = delete;

  /// Least distance over the moving pairs with the workpiece at X_WP and the robot base at
  /// X_WB. Mesh pairs are tested for overlap first (FCL's distance returns 0 or -1 for
  /// overlapping meshes).
  Clearance Query(const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WB) const;
  /// The same over the fixed pairs.
  Clearance QueryFixed(const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WB) const;
  /// Every fixed pair that fails at X_WP, X_WB, nearest first: bodies closer than `clearance`
  /// (m), overlapping furniture (distance minus the depth), and per obstacle the nearest path
  /// point p_P (in P) closer than `clearance`, of the point-obstacle pairs that do not move.
  std::vector<Clearance> FixedViolations(const std::vector<Eigen::Vector3d>& points_P,
                                         const Eigen::Isometry3d& X_WP,
                                         const Eigen::Isometry3d& X_WB, double clearance) const;
  /// Every checked pair (moving or fixed) closer than `clearance` (m), and overlapping
  /// furniture, nearest first.
  std::vector<Clearance> Violations(const Eigen::Isometry3d& X_WP, const Eigen::Isometry3d& X_WB,
                                    double clearance) const;

  /// Least distance of the points p_P (in P) to the obstacles they are checked against, over
  /// the moving point-obstacle pairs (`moving`: the part's or the obstacle's frame varies
  /// without the other) or the fixed ones; Clearance::point says which point.
  Clearance QueryPoints(const std::vector<Eigen::Vector3d>& points_P, const Eigen::Isometry3d& X_WP,
                        const Eigen::Isometry3d& X_WB, bool moving) const;
  /// Every point closer than `clearance` to an obstacle, moving or fixed, per point its nearest
  /// such obstacle, in point order.
  std::vector<Clearance> PointViolations(const std::vector<Eigen::Vector3d>& points_P,
                                         const Eigen::Isometry3d& X_WP,
                                         const Eigen::Isometry3d& X_WB, double clearance) const;

  /// Whether any moving pair exists (of bodies, or of path points and obstacles).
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

  /// Which bodies a query checks: the tool's contacts depend on the flange's pose only, so
  /// that configurations sharing it (the branches of one TCP pose) can share them.
  enum class Parts { kAll, kTool, kLinks };

  /// The first body pair in contact (the tool, then link meshes, then link capsules, each in
  /// chain order; obstacles in scene order, then the workpiece) with the arm at the frames
  /// ForwardKinematics left in `data` (X_BJ, X_BT), of the bodies `parts` names. `model` is
  /// the scene's robot (the one the instance was built from: its link meshes are per joint).
  ArmContact Query(const robot::RobotModel& model, const robot::KinematicsData& data,
                   Parts parts = Parts::kAll) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool has_links_ = false;
};

}  // namespace workcell::placement
