#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "workcell/placement/profile_set.h"
#include "workcell/placement/region.h"
#include "workcell/placement/scene.h"

namespace workcell::placement {

/// Settings of the placement search (a global phase, then local refinement).
struct PlacementOptions {
  /// Halton points over the bounds in the global phase.
  int global_samples = 512;
  /// Best global points refined by LN_COBYLA (the scene's initial pose is always one more).
  int starts = 6;
  /// Evaluations per local refinement.
  int local_evaluations = 300;
  /// Seed of the Halton sequence's random shift: same seed, same result.
  std::uint64_t seed = 1;
  /// Spacing of the path points (m); 0: half the HPA cell, as `check` uses.
  double spacing = 0.0;
  /// Lattice step of the region's distance tables (m); 0: half the HPA cell.
  double table_step = 0.0;
  /// Margin added to placement.margin (m), because the HPA's boundary is known only to about
  /// half a grid cell (the boundary runs through cell centres); negative: half the HPA cell.
  double boundary_allowance = -1.0;

  bool IsValid(std::string* error) const;
};

enum class PlacementStatus {
  kFeasible,    ///< every constraint holds at the returned placement
  kInfeasible,  ///< none found: the returned placement is the least violating one
};

/// What the search found.
struct PlacementResult {
  PlacementStatus status = PlacementStatus::kInfeasible;
  Objective objective = Objective::kMaxMargin;
  double value = 0.0;     ///< objective at the result (m, index fraction, or m^2-like)
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double min_margin = 0.0;     ///< smallest path-point margin (m), by the tabulated distance
  double min_clearance = 0.0;  ///< least distance between bodies that must not touch (m)
  std::string clearance_pair;  ///< which pair that is
  double min_index = 0.0;      ///< smallest performance-map value along the paths / index_max
  /// For an infeasible result: the constraint violated most ("margin" or "clearance") and by
  /// how much (m, positive).
  std::string violated;
  double violation = 0.0;
  int evaluations = 0;
  double seconds = 0.0;
  std::vector<std::string> varied;  ///< names of the variables searched, e.g. "workpiece.x"

  bool feasible() const { return status == PlacementStatus::kFeasible; }
  /// One line: status, objective value, margin, clearance, evaluations, time.
  std::string BriefReport() const;
};

/// Called with evaluations done and the budget.
using PlacementProgress = std::function<void(int done, int budget)>;

/// Places the workpiece and/or the robot base (scene.placement.vary) within their bounds so that
/// every path point is at least placement.margin inside the region and no two bodies are closer
/// than placement.clearance, optimising placement.objective. `region` is in the HPA frame H of
/// the robot. Deterministic for given options.
/// @throws InputError for options or scenes that cannot be searched (nothing to vary, the
///         max_index objective without a performance map).
PlacementResult OptimizePlacement(const Scene& scene, const HpaRegion& region,
                                  const HpaProfileSet& profiles, const PlacementOptions& options,
                                  const PlacementProgress& progress = {});

}  // namespace workcell::placement
