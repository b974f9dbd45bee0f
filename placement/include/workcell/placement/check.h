#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "workcell/hpa/hpa.h"
#include "workcell/placement/hpa_file.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"

namespace workcell::placement {

/// The scene's HPA profile set: read from its hpa.file, or computed with its settings
/// (`progress` reports the sampling). Takes about 0.1 s for 2,000,000 samples, so nothing is
/// cached. @throws InputError as the reader or ComputeHpa do.
HpaProfileSet SceneProfiles(const Scene& scene, const hpa::ProgressCallback& progress = {});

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
};

/// Densifies each path (at most `spacing` between points, vertices kept), maps its points
/// p_W = X_WP p_P, p_H = X_WH^-1 p_W, and classifies them against the region (given in H).
CheckResult CheckPaths(const HpaRegion& region, const Eigen::Isometry3d& X_WH,
                       const Eigen::Isometry3d& X_WP, const std::vector<Polyline>& paths,
                       double spacing);

/// check.json (design schema: every point with p_W, r, z, inside, margin; lengths in metres).
std::string CheckJson(const CheckResult& result);

/// A body's outline seen from above, in H's x-y plane (m), for the top view.
struct Outline {
  std::string name;
  std::vector<Eigen::Vector2d> xy_H;  ///< a closed polygon
  std::string colour;                 ///< SVG colour
};

/// check.svg: the (r, z) profiles with every point projected, inside and outside told apart,
/// and a top view of H with the reachable sectors (and `outlines`, when given). `title`
/// replaces the default heading when not empty.
std::string CheckSvg(const CheckResult& result, const HpaRegion& region,
                     const std::vector<Outline>& outlines = {}, const std::string& title = "");

/// A one-line-per-path summary table (points, outside, worst margin in mm).
std::string CheckSummary(const CheckResult& result);

}  // namespace workcell::placement
