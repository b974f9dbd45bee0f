#include "workcell/placement/support.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "workcell/common/number_format.h"
#include "workcell/placement/tessellation.h"
#include "workcell/robot/pose.h"

namespace workcell::placement {
namespace {

// A body axis within this of W's z is vertical (rad, as sine).
constexpr double kVertical = 1e-6;
// The footprint: the part's points within this of its lowest point (m).
constexpr double kFootprintBand = 1e-3;

double Yaw(const Eigen::Matrix3d& R) { return robot::RpyFromRotation(R).z(); }

// R without its yaw: RotationFromRpy(roll, pitch, 0).
Eigen::Matrix3d WithoutYaw(const Eigen::Matrix3d& R) {
  Eigen::Vector3d rpy = robot::RpyFromRotation(R);
  rpy.z() = 0.0;
  return robot::RotationFromRpy(rpy);
}

}  // namespace

int VerticalAxis(const Shape& shape, const Eigen::Matrix3d& R) {
  const auto vertical = [&](int k) { return R.col(k).head<2>().norm() < kVertical; };
  if (shape.kind == Shape::Kind::kCylinder) return vertical(2) ? 2 : -1;
  if (shape.kind != Shape::Kind::kBox) return -1;
  for (int k = 0; k < 3; ++k) {
    if (vertical(k)) return k;
  }
  return -1;
}

bool SupportGeometry::Make(const Scene& scene, SupportGeometry* out, std::string* error) {
  const auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (scene.support < 0 || scene.support >= static_cast<int>(scene.obstacles.size())) {
    return fail("names no obstacle");
  }
  const Obstacle& support = scene.obstacles[scene.support];
  SupportGeometry g;
  g.name = support.name;
  g.inset = scene.support_inset;
  if (support.attach != Frame::kWorld) {
    return fail("'" + support.name + "' is attached to the " +
                std::string(ToString(support.attach)) +
                ": a support stands in the world (attach a fixture to the workpiece, and support "
                "the part by what it stands on)");
  }
  const Eigen::Isometry3d& X_WS = support.X_AO;
  const std::string top_face =
      " (a top face is a horizontal face at the top of the body that the part can stand on: the "
      "top of a box one of whose edges is vertical, or the end of a cylinder standing on it)";
  if (support.shape.kind == Shape::Kind::kBox) {
    const int vertical = VerticalAxis(support.shape, X_WS.linear());
    if (vertical < 0) {
      return fail("'" + support.name + "' is a box with no vertical edge: it has no top face" +
                  top_face);
    }
    const int ax = (vertical + 1) % 3, ay = (vertical + 2) % 3;
    g.vertical_axis = vertical;
    g.top_z = X_WS.translation().z() + 0.5 * support.shape.box_size[vertical];
    g.bottom_z = X_WS.translation().z() - 0.5 * support.shape.box_size[vertical];
    g.centre = X_WS.translation().head<2>();
    g.axis_x = X_WS.linear().col(ax).head<2>().normalized();
    g.half_x = 0.5 * support.shape.box_size[ax];
    g.half_y = 0.5 * support.shape.box_size[ay];
  } else if (support.shape.kind == Shape::Kind::kCylinder) {
    if (VerticalAxis(support.shape, X_WS.linear()) < 0) {
      return fail("'" + support.name +
                  "' is a cylinder whose axis is not vertical (on its side): "
                  "it has no top face" +
                  top_face);
    }
    g.disc = true;
    g.top_z = X_WS.translation().z() + 0.5 * support.shape.height;
    g.bottom_z = X_WS.translation().z() - 0.5 * support.shape.height;
    g.centre = X_WS.translation().head<2>();
    g.radius = support.shape.radius;
  } else {
    return fail("'" + support.name +
                "' is a mesh: expected a box or a cylinder, whose top face "
                "is known" +
                top_face);
  }
  const double inner = g.disc ? g.radius : std::min(g.half_x, g.half_y);
  if (!(g.inset < inner)) {
    return fail("support_inset " + FormatNumber(g.inset) + " m leaves nothing of '" + support.name +
                "''s top face, " + FormatNumber(2 * inner) + " m across");
  }
  const Shape& part = scene.workpiece_mesh;
  if (part.kind == Shape::Kind::kNone) {
    return fail("the part has no shape to rest with: give workpiece.mesh");
  }
  const Eigen::Matrix3d R0 = WithoutYaw(scene.X_WP.linear());
  const TriangleMesh mesh = ShapeMesh(part);
  g.part_bottom = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& v : mesh.vertices)
    g.part_bottom = std::min(g.part_bottom, (R0 * v).z());
  std::vector<Eigen::Vector2d> low;
  for (const Eigen::Vector3d& v : mesh.vertices) {
    const Eigen::Vector3d r = R0 * v;
    if (r.z() <= g.part_bottom + kFootprintBand) low.push_back(r.head<2>());
  }
  g.footprint = ConvexHull(std::move(low));
  g.adjustable = scene.workpiece_bounds.z.has_value();
  // A riser stands on the floor (z = 0 in W), or lower where the support itself reaches lower.
  g.bottom_z = std::min(0.0, g.bottom_z);
  // The part's lowest point on the floor itself is a riser of no height (kMinHeight in Placed).
  if (g.adjustable && !(scene.workpiece_bounds.z->first + g.part_bottom >= g.bottom_z)) {
    return fail("workpiece.bounds.z from " + FormatNumber(scene.workpiece_bounds.z->first) +
                " m puts the part's lowest point below the floor under '" + support.name + "' (" +
                FormatNumber(g.bottom_z) + " m), where its riser stands");
  }
  *out = std::move(g);
  return true;
}

Obstacle SupportGeometry::Placed(const Obstacle& support, const Eigen::Isometry3d& X_WP) const {
  if (!adjustable) return support;
  constexpr double kMinHeight = 1e-3;
  const double top = std::max(X_WP.translation().z() + part_bottom, bottom_z + kMinHeight);
  Obstacle riser = support;
  if (riser.shape.kind == Shape::Kind::kBox) {
    riser.shape.box_size[vertical_axis] = top - bottom_z;
  } else {
    riser.shape.height = top - bottom_z;
  }
  riser.X_AO.translation().z() = 0.5 * (top + bottom_z);
  return riser;
}

bool HasPedestal(const Scene& scene) { return scene.robot_bounds.z.has_value(); }

std::pair<Shape, Eigen::Isometry3d> PedestalAt(const Scene& scene, const Eigen::Isometry3d& X_WB) {
  if (!HasPedestal(scene)) return {scene.footprint, scene.X_BFoot};
  // The footprint's vertical axis in B (the loader checked that it has one), its top in B.
  const int axis = VerticalAxis(scene.footprint, scene.X_BFoot.linear());
  const double half = scene.footprint.kind == Shape::Kind::kBox
                          ? 0.5 * scene.footprint.box_size[axis]
                          : 0.5 * scene.footprint.height;
  const double top_B = scene.X_BFoot.translation().z() + half;
  const double top_W = X_WB.translation().z() + top_B;
  constexpr double kMinHeight = 1e-3;
  const double height = std::max(top_W, kMinHeight);  // from the floor, z = 0
  Shape pedestal = scene.footprint;
  if (pedestal.kind == Shape::Kind::kBox) {
    pedestal.box_size[axis] = height;
  } else {
    pedestal.height = height;
  }
  Eigen::Isometry3d X_BFoot = scene.X_BFoot;
  X_BFoot.translation().z() = top_B - 0.5 * height;
  return {pedestal, X_BFoot};
}

std::vector<Obstacle> PlacedObstacles(const Scene& scene, const Eigen::Isometry3d& X_WP) {
  std::vector<Obstacle> obstacles = scene.obstacles;
  if (scene.support >= 0 && scene.workpiece_bounds.z) {
    SupportGeometry g;
    if (SupportGeometry::Make(scene, &g, nullptr)) {
      obstacles[scene.support] = g.Placed(scene.obstacles[scene.support], X_WP);
    }
  }
  return obstacles;
}

std::vector<Eigen::Vector2d> SupportGeometry::FootprintAt(const Eigen::Isometry3d& X_WP) const {
  const double yaw = Yaw(X_WP.linear());
  const Eigen::Rotation2Dd R(yaw);
  std::vector<Eigen::Vector2d> out;
  out.reserve(footprint.size());
  for (const Eigen::Vector2d& q : footprint) out.push_back(R * q + X_WP.translation().head<2>());
  return out;
}

double SupportGeometry::FootprintInside(const Eigen::Isometry3d& X_WP) const {
  double least = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d axis_y(-axis_x.y(), axis_x.x());
  for (const Eigen::Vector2d& w : FootprintAt(X_WP)) {
    const Eigen::Vector2d d = w - centre;
    double inside;
    if (disc) {
      inside = radius - d.norm();
    } else {
      const double ex = std::abs(d.dot(axis_x)) - half_x, ey = std::abs(d.dot(axis_y)) - half_y;
      // Inside: the nearer edge; outside: the distance to the rectangle.
      inside = (ex <= 0.0 && ey <= 0.0)
                   ? -std::max(ex, ey)
                   : -Eigen::Vector2d(std::max(ex, 0.0), std::max(ey, 0.0)).norm();
    }
    least = std::min(least, inside);
  }
  return least;
}

}  // namespace workcell::placement
