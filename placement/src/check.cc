#include "workcell/placement/check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <utility>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/common/precondition.h"
#include "workcell/hpa/hpa_frame.h"
#include "workcell/placement/support.h"

namespace workcell::placement {

HpaRegion SceneRegion(const Scene& scene, const HpaProfileSet& profiles) {
  const robot::RevoluteJoint& joint1 = scene.robot.joints.front();
  // A joint 1 about -z of H turns the arm to -q1.
  if (hpa::Joint1Sense(scene.robot) < 0) {
    return HpaRegion(profiles.front, profiles.back, -joint1.q_max, -joint1.q_min);
  }
  return HpaRegion(profiles.front, profiles.back, joint1.q_min, joint1.q_max);
}

Eigen::Isometry3d SceneHpaPose(const Scene& scene) {
  return scene.X_WB * hpa::HpaFrame(scene.robot);
}

hpa::ToolCone ProcessCone(const Scene& scene) {
  constexpr double kAlong = 1e-9;  // ToolCone's own tolerance on the axis's x and y in H
  const auto fail = [&](const std::string& what) {
    throw InputError(scene.path + ": no process HPA cone: " + what);
  };
  const Eigen::Isometry3d X_WH = SceneHpaPose(scene);
  if (std::abs(X_WH.rotation()(2, 2)) < 1.0 - kAlong) {
    fail(
        "joint 1's axis is not vertical in the world (robot.base's roll or pitch), so a yaw "
        "of the part or the base would turn a path's tool axis away from it");
  }
  if (scene.paths.empty()) fail("the scene has no path");
  const Eigen::Matrix3d R_HP = X_WH.rotation().transpose() * scene.X_WP.rotation();
  hpa::ToolCone cone;
  for (std::size_t k = 0; k < scene.paths.size(); ++k) {
    const Polyline& path = scene.paths[k];
    const ProcessSettings& process = scene.path_process[k];
    const std::string name = "path " + path.name;
    if (!path.axes_P.empty()) fail(name + " gives per-point tool axes");
    if (process.tool_axis.kind == ToolAxis::Kind::kNormal) {
      fail(name +
           ": tool_axis is `normal` (it follows the surface): expected a direction [x, y, z]");
    }
    if (process.tool_axis.kind != ToolAxis::Kind::kDirection) fail(name + " gives no tool_axis");
    const Eigen::Vector3d a_H = R_HP * process.tool_axis.direction_P;
    if (std::abs(a_H.x()) > kAlong || std::abs(a_H.y()) > kAlong) {
      fail(name + ": tool_axis [" + FormatNumber(a_H.x()) + ", " + FormatNumber(a_H.y()) + ", " +
           FormatNumber(a_H.z()) +
           "] in H at the scene's poses: expected it along joint 1's "
           "axis, [0, 0, -1] or [0, 0, 1]");
    }
    const Eigen::Vector3d axis(0.0, 0.0, a_H.z() < 0 ? -1.0 : 1.0);
    if (k > 0 && axis != cone.axis_H) {
      fail(name + "'s tool_axis points " + (a_H.z() < 0 ? "down" : "up") + " in H, path " +
           scene.paths[0].name + "'s the other way");
    }
    cone.axis_H = axis;
    cone.tilt = std::max(cone.tilt, process.tilt + std::abs(process.travel_angle));
  }
  if (!(cone.tilt < 0.5 * std::numbers::pi)) {
    fail("tilt + |travel_angle| reaches " + FormatNumber(cone.tilt * 180.0 / std::numbers::pi) +
         " deg: expected less than 90 deg");
  }
  return cone;
}

CheckResult CheckPaths(const HpaRegion& region, const Eigen::Isometry3d& X_WH,
                       const Eigen::Isometry3d& X_WP, const std::vector<Polyline>& paths,
                       double spacing) {
  CheckResult result;
  result.spacing = spacing;
  result.worst_margin = std::numeric_limits<double>::infinity();
  const Eigen::Isometry3d X_HW = X_WH.inverse();
  for (const Polyline& polyline : paths) {
    CheckedPath path;
    path.name = polyline.name;
    path.worst_margin = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector3d& p_P : Densify(polyline, spacing)) {
      CheckedPoint point;
      point.p_W = X_WP * p_P;
      point.p_H = X_HW * point.p_W;
      point.r = std::hypot(point.p_H.x(), point.p_H.y());
      point.z = point.p_H.z();
      point.margin = region.SignedDistance(point.p_H);
      point.inside = region.Contains(point.p_H);
      path.outside += point.inside ? 0 : 1;
      path.worst_margin = std::min(path.worst_margin, point.margin);
      path.points.push_back(point);
    }
    result.points += static_cast<int>(path.points.size());
    result.outside += path.outside;
    result.worst_margin = std::min(result.worst_margin, path.worst_margin);
    result.paths.push_back(std::move(path));
  }
  result.inside = result.outside == 0;
  return result;
}

CollisionCheck CheckCollisions(const Scene& scene, double spacing) {
  CollisionCheck check;
  check.clearance = scene.placement.clearance;
  const CollisionWorld world(scene);
  // Closer than the clearance by more than the search's tolerance.
  const double limit = check.clearance - kClearanceTolerance;
  check.pairs = world.Violations(scene.X_WP, scene.X_WB, limit);
  std::vector<Eigen::Vector3d> points_P;
  std::vector<std::pair<int, int>> which;  // (path, point) of each
  for (std::size_t k = 0; k < scene.paths.size(); ++k) {
    const std::vector<Eigen::Vector3d> dense = Densify(scene.paths[k], spacing);
    for (std::size_t i = 0; i < dense.size(); ++i) {
      points_P.push_back(dense[i]);
      which.emplace_back(static_cast<int>(k), static_cast<int>(i));
    }
  }
  for (const Clearance& c : world.PointViolations(points_P, scene.X_WP, scene.X_WB, limit)) {
    PointContact contact;
    contact.path = scene.paths[which[c.point].first].name;
    contact.point = which[c.point].second + 1;
    contact.obstacle = c.pair.substr(c.pair.find('/') + 1);
    contact.distance = c.distance;
    contact.p_W = scene.X_WP * points_P[c.point];
    check.points.push_back(std::move(contact));
  }
  if (scene.support >= 0) {
    SupportGeometry support;
    std::string why;
    WORKCELL_CHECK(SupportGeometry::Make(scene, &support, &why));
    check.support = support.name;
    // An adjustable support rises to the part wherever its z bounds allow.
    const double z = scene.X_WP.translation().z();
    check.support_gap = !support.adjustable                   ? z - support.SupportedZ()
                        : z < scene.workpiece_bounds.z->first ? z - scene.workpiece_bounds.z->first
                        : z > scene.workpiece_bounds.z->second
                            ? z - scene.workpiece_bounds.z->second
                            : 0.0;
    check.footprint_inside = support.FootprintInside(scene.X_WP);
    check.support_inset = support.inset;
    check.rests = std::abs(check.support_gap) <= kRestTolerance &&
                  check.footprint_inside >= support.inset - kRestTolerance;
  }
  return check;
}

}  // namespace workcell::placement
