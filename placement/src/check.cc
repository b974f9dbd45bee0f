#include "workcell/placement/check.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "workcell/common/check.h"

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

Eigen::Isometry3d SceneHpaPose(const Scene& scene) { return scene.X_WB * hpa::HpaFrame(scene.robot); }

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
    check.support_gap = !support.adjustable ? z - support.SupportedZ()
                        : z < scene.workpiece_bounds.z->first
                            ? z - scene.workpiece_bounds.z->first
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
