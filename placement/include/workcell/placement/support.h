#pragma once

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "workcell/placement/scene.h"

namespace workcell::placement {

/// The top face of the body a part rests on (`workpiece.support`) and the part's footprint, in
/// W: what fixes the part's z and keeps it on the face while x, y and yaw vary.
///
/// A top face is a horizontal face at the top of the body that the part can stand on: the top
/// of a box one of whose edges is vertical (a rectangle), or the top end of a cylinder standing
/// on an end (a disc). The footprint is the convex hull of the part's points within 1 mm of its
/// lowest point. Yaw about the vertical changes neither the part's lowest height nor the
/// footprint's shape, only where it lies, so both are computed once.
struct SupportGeometry {
  std::string name;    ///< the support's name
  double top_z = 0.0;  ///< height of the face in W (m)
  bool disc = false;   ///< a cylinder's end (else a box's top rectangle)
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();   ///< of the face, in W's xy (m)
  Eigen::Vector2d axis_x = Eigen::Vector2d::UnitX();  ///< rectangle: unit direction of its half_x
  double half_x = 0.0, half_y = 0.0;                  ///< rectangle: half edge lengths (m)
  double radius = 0.0;                                ///< disc
  double inset = 0.0;                                 ///< Scene::support_inset (m)
  /// A fixture of adjustable height (workpiece.bounds.z with the support): the part's z varies
  /// and the support's top follows its lowest point, as a riser from the floor.
  bool adjustable = false;
  /// Where a riser stands (m, in W): the floor, z = 0, or the support's lowest point if lower.
  double bottom_z = 0.0;
  int vertical_axis = 2;  ///< the support shape's axis along W's z (a box's; 2 for a cylinder)
  /// Height of the part's lowest point above its frame's origin, z of R_WP v minimised over the
  /// part's vertices v (the same at every yaw), m.
  double part_bottom = 0.0;
  /// The footprint in the part frame turned to yaw 0 (R0 v, R0 = R_WP without its yaw), xy, m:
  /// counter-clockwise hull vertices.
  std::vector<Eigen::Vector2d> footprint;

  /// Builds the geometry of scene.support (>= 0). False, with why in *error (e.g. "a cylinder
  /// whose axis is not vertical has no top face: ..."), when the support has no top face, is
  /// attached to the part or the robot, or the part has no shape to rest with.
  static bool Make(const Scene& scene, SupportGeometry* out, std::string* error);

  /// The part frame's z (m, in W) that puts the part's lowest points on the face.
  double SupportedZ() const { return top_z - part_bottom; }

  /// The footprint at the part pose X_WP: its least distance inside the face's edge (m,
  /// positive inside, negative outside; the vertices' least, which for a convex footprint on a
  /// convex face is the footprint's).
  double FootprintInside(const Eigen::Isometry3d& X_WP) const;

  /// The footprint's vertices in W's xy at X_WP (for figures and tests).
  std::vector<Eigen::Vector2d> FootprintAt(const Eigen::Isometry3d& X_WP) const;

  /// The support as it stands with the part at X_WP: itself, or for an adjustable one the riser
  /// from the floor (bottom_z) to the part's lowest point, with the support's outline (its
  /// shape's vertical extent and pose changed; at least 1 mm high).
  Obstacle Placed(const Obstacle& support, const Eigen::Isometry3d& X_WP) const;
};

/// The axis of a box or cylinder posed with rotation R that lies along the vertical (within
/// 1e-6 rad): a box's first such axis 0, 1 or 2, a cylinder's 2 (its own axis); -1 when there is
/// none, or for other shapes. What has one has a top face and can grow into a riser or pedestal.
int VerticalAxis(const Shape& shape, const Eigen::Matrix3d& R);

/// A robot on a pedestal of adjustable height (robot.bounds.z): the footprint, a box or
/// cylinder with a vertical axis in B, extended down to the floor (z = 0 in W) from its top,
/// whatever the base's height. Returns the footprint's shape and pose in B for the base at
/// X_WB (unchanged when the scene has no robot.bounds.z).
std::pair<Shape, Eigen::Isometry3d> PedestalAt(const Scene& scene, const Eigen::Isometry3d& X_WB);

/// Whether robot.bounds.z makes the footprint a pedestal.
bool HasPedestal(const Scene& scene);

/// Every obstacle of the scene as it stands with the part at X_WP (a support of adjustable
/// height as its riser), in scene order.
std::vector<Obstacle> PlacedObstacles(const Scene& scene, const Eigen::Isometry3d& X_WP);

}  // namespace workcell::placement
