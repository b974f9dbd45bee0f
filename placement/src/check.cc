#include "workcell/placement/check.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "workcell/hpa/hpa_frame.h"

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

}  // namespace workcell::placement
