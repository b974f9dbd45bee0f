#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "workcell/hpa/hpa.h"
#include "workcell/placement/check.h"
#include "workcell/placement/optimizer.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"
#include "workcell/robot/robot_model.h"

namespace workcell::io {

/// hpa.svg: the coloured cells (by largest index value), the rough and smoothed boundary of each
/// threshold, axes in metres with labels, and a legend.
std::string HpaSvg(const hpa::HpaResult& result);

/// A body's outline seen from above, in H's x-y plane (m), for the top view.
struct Outline {
  std::string name;
  std::vector<Eigen::Vector2d> xy_H;  ///< a closed polygon
  std::string colour;                 ///< SVG colour
};

/// check.svg: the (r, z) profiles with every point projected, inside and outside told apart,
/// and a top view of H with the reachable sectors (and `outlines`, when given). `title`
/// replaces the default heading when not empty.
std::string CheckSvg(const placement::CheckResult& result, const placement::HpaRegion& region,
                     const std::vector<Outline>& outlines = {}, const std::string& title = "");

/// check.svg as `workcell check` writes it: CheckSvg(result, region) and, when result.execution
/// was checked, below the views a block per checked path, titled with its name, of two plots
/// against the point number along the (densified) path: the index of each point's solution
/// (fraction of index_max) with a dashed line at min_index, a red marker on every point below it
/// and the failing point labelled with its reason; and the six joints, each normalised to
/// `robot`'s limits for it (0% = q_min, 100% = q_max, both drawn; the legend gives them in deg).
/// Polylines of long paths are decimated (the smallest and largest value of each bucket kept, at
/// most about 400 points). Without a checked execution the bytes are CheckSvg(result, region)'s.
/// @throws std::logic_error when there are panels to draw and `robot` has not 6 joints.
std::string CheckSvg(const placement::CheckResult& result, const placement::HpaRegion& region,
                     const robot::RobotModel& robot);

/// place.svg: a top view of the placed cell (obstacles, footprint, workpiece, the reachable
/// sectors of the HPA, path points) and the (r, z) side view with the profiles and the points;
/// when result.execution was checked, its index and joint plots per path as in check.svg.
std::string PlaceSvg(const placement::Scene& scene, const placement::PlacementResult& result,
                     const placement::HpaRegion& region);

}  // namespace workcell::io
