#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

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
};

/// Densifies each path (at most `spacing` between points, vertices kept), maps its points
/// p_W = X_WP p_P, p_H = X_WH^-1 p_W, and classifies them against the region (given in H).
CheckResult CheckPaths(const HpaRegion& region, const Eigen::Isometry3d& X_WH,
                       const Eigen::Isometry3d& X_WP, const std::vector<Polyline>& paths,
                       double spacing);

}  // namespace workcell::placement
