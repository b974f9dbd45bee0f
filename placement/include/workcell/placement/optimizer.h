#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/placement/collision.h"
#include "workcell/placement/execution.h"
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
  /// Distinct candidates kept in PlacementResult::alternatives (region and clearance met by the
  /// exact distance, best first, at least `alternative_separation` apart), for a later check
  /// such as VerifyPlacementByExecution; >= 1. Default 32.
  int alternatives = 32;
  /// Two candidates are distinct when some varied value differs by more than this fraction of
  /// its bound range, in [0, 1]. Default 0.1.
  double alternative_separation = 0.1;
  /// When set and the paths give an orientation (HasOrientation): the candidates are executed
  /// within the search, with these options at `spacing` (0: half the HPA cell), as
  /// VerifyPlacementByExecution does; with the max_index objective the executed worst index is
  /// then refined by a compass search over the varied values. Empty: region and clearance only.
  std::optional<ExecutionOptions> execution;
  /// Executions the max_index refinement may spend, >= 0 (0: none). Default 24.
  int execution_refinements = 24;

  bool IsValid(std::string* error) const;
};

enum class PlacementStatus {
  kFeasible,    ///< every constraint holds at the returned placement
  kInfeasible,  ///< none found: the returned placement is the least violating one
  /// Region and clearance hold at some candidates, but none of those verified executes its
  /// paths (VerifyPlacementByExecution): the returned placement is the best candidate and
  /// PlacementResult::execution says which path fails, where and why.
  kNotExecutable,
  /// A pair that no varied pose moves (two bodies, or a path point and an obstacle) is closer
  /// than the clearance at the scene's poses, so no placement can help: found before any search
  /// (PlacementResult::clearance_pair, min_clearance, violation say which, how close, by how
  /// much). Allow the contact or move one of them.
  kFixedCollision,
};

/// "feasible", "infeasible", "not_executable", "fixed_collision".
std::string_view ToString(PlacementStatus status);

/// One placement the search found, with what the exact region distance and FCL say of it.
struct PlacementCandidate {
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double value = 0.0;          ///< objective at the candidate (as PlacementResult::value)
  double min_margin = 0.0;     ///< smallest path-point margin (m), exact region distance
  double min_clearance = 0.0;  ///< least distance between bodies that must not touch (m)
  std::string clearance_pair;
  double min_index = 0.0;  ///< smallest performance-map value along the paths / index_max
  /// With a support: how far the part's footprint lies inside the support's top face edge (m),
  /// else infinity.
  double footprint_inside = std::numeric_limits<double>::infinity();
  /// The capability map at the paths' required axes: the least (map value - min_index) over
  /// the points, fraction of index_max (negative: the map says some point's axis falls short);
  /// infinity without a map.
  double min_capability = std::numeric_limits<double>::infinity();
  /// An estimate of the executed worst index at the candidate (fraction of index_max): the
  /// least over the path points of the performance map's value, or of the capability map's in
  /// the process's cone where it is asked. Not a bound: the maps keep the best orientation they
  /// sampled, and executions, which refine the orientation, reach up to about 0.2 more.
  double index_bound = std::numeric_limits<double>::infinity();
  std::vector<double> values;  ///< the varied values (m, rad), in PlacementResult::varied order
  /// The scene's own pose (clamped into the bounds): always kept when it meets region and
  /// clearance, however near another candidate.
  bool initial = false;
  /// Found by the executed-index refinement (max_index), not by the search.
  bool refined = false;
  /// The search phase that found it: 0 for every varied value, with vary: both 1 for the
  /// workpiece's alone and 2 for the base's alone.
  int phase = 0;
};

/// A stretch of one path's points where the capability map says the tool's axis cannot be held
/// at min_index: consecutive densified points `first_point` to `last_point` (from 0).
struct MapShortfall {
  int path = 0;      ///< into Scene::paths
  std::string name;  ///< the path's name
  int first_point = 0, last_point = 0;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  ///< the stretch's worst point, world (m)
  double value = 0.0;      ///< the map's best index there with the axis in the cone (/ index_max)
  double min_index = 0.0;  ///< what the path asks (/ index_max)
  double r_min = 0.0, r_max = 0.0;  ///< the stretch's distance from joint 1's axis (m)
};

/// What the search found.
struct PlacementResult {
  PlacementStatus status = PlacementStatus::kInfeasible;
  Objective objective = Objective::kMaxMargin;
  /// Objective at the result (m, index fraction, or m and rad combined): for max_index with
  /// an execution that passes, the executed worst index, else the search's estimate.
  double value = 0.0;
  /// The objective as the search estimated it (the region distance, the performance map).
  double search_value = 0.0;
  /// When the result executes: the least worst index along its executed paths (fraction of
  /// index_max), else NaN.
  double executed_index = std::numeric_limits<double>::quiet_NaN();
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  double min_margin = 0.0;     ///< smallest path-point margin (m), by the tabulated distance
  double min_clearance = 0.0;  ///< least distance between bodies that must not touch (m)
  std::string clearance_pair;  ///< which pair that is
  double min_index = 0.0;      ///< smallest performance-map value along the paths / index_max
  /// With a support: how far the part's footprint lies inside its top face's edge (m), else
  /// infinity.
  double footprint_inside = std::numeric_limits<double>::infinity();
  /// For an infeasible result: the constraint violated most ("margin" or "clearance") and by
  /// how much (m, positive).
  std::string violated;
  double violation = 0.0;
  /// kFixedCollision: every fixed pair that fails, nearest first (CollisionWorld::
  /// FixedViolations; a path point's pair names the point); the first is clearance_pair.
  std::vector<Clearance> fixed_collisions;
  int evaluations = 0;
  double seconds = 0.0;
  /// The capability map's orientation preference (HpaProfileSet::capability and paths with an
  /// orientation): the points it was asked at (0: not used), and at the result the least
  /// (map value - min_index), fraction of index_max. Candidates the map passes rank first.
  int orientation_points = 0;
  double min_capability = std::numeric_limits<double>::infinity();
  /// Where the map falls short at the returned placement, path by path (OptimizePlacement's
  /// answer; VerifyPlacementByExecution alone leaves it as it was); empty when the map passes
  /// every point or is not asked.
  std::vector<MapShortfall> map_shortfalls;
  /// One search phase: "global" (the Halton points), "local" (COBYLA), "exact" (the exact
  /// region distance on the candidates), "execution" (VerifyPlacementByExecution: evaluations
  /// are the candidates executed), "refinement" (max_index: the compass search's executions);
  /// seconds are wall time.
  struct Phase {
    std::string name;
    int evaluations = 0;
    double seconds = 0.0;
  };
  std::vector<Phase> phases;
  std::vector<std::string> varied;  ///< names of the variables searched, e.g. "workpiece.x"
  /// Candidates meeting region and clearance (exact), best first, distinct
  /// (PlacementOptions::alternative_separation) among those of one search phase (vary: both
  /// searches all the varied values, the workpiece's alone and the base's alone), and the
  /// scene's own pose whenever it meets them (PlacementCandidate::initial): the first is the
  /// result when status is kFeasible; empty when it is kInfeasible.
  std::vector<PlacementCandidate> alternatives;
  /// Set by VerifyPlacementByExecution: the execution at the returned placement, and how many
  /// executions it took (alternatives, and the refinement's steps: its phase's evaluations;
  /// 0 when the paths give no orientation).
  std::optional<ExecutionResult> execution;
  int candidates_verified = 0;
  /// Why execution was not checked (no orientation given, --no-execution, no feasible
  /// placement), or empty.
  std::string execution_skipped;

  bool feasible() const { return status == PlacementStatus::kFeasible; }
  /// One line: status, objective value, margin, clearance, evaluations, time.
  std::string BriefReport() const;
};

/// A violation (m, > 0) in mm as messages print it: one decimal from 1 mm ("29305.4 mm"), two
/// significant digits below ("0.012 mm"), so that a violation never reads "0.0 mm".
std::string FormatViolation(double metres);

/// Called with evaluations done and the budget.
using PlacementProgress = std::function<void(int done, int budget)>;

/// Places the workpiece and/or the robot base (scene.placement.vary) within their bounds so that
/// every path point is at least placement.margin inside the region and no two bodies are closer
/// than placement.clearance, optimising placement.objective. `region` is in the HPA frame H of
/// the robot. Deterministic for given options.
/// @throws InputError for options or scenes that cannot be searched (nothing to vary, the
///         max_index objective without a performance map).
/// With options.execution, `execution_progress` is called with the candidates executed and
/// their number.
PlacementResult OptimizePlacement(const Scene& scene, const HpaRegion& region,
                                  const HpaProfileSet& profiles, const PlacementOptions& options,
                                  const PlacementProgress& progress = {},
                                  const PlacementProgress& execution_progress = {});

/// Executes the paths (ExecutePaths, points at most `spacing` m apart) at result->alternatives,
/// best first, and makes the first that executes the result (status kFeasible, its poses and
/// values); with the max_index objective, the one of highest executed worst index instead
/// (every alternative is executed, highest PlacementCandidate::index_bound first, each against
/// the best executed so far), its value that index. When none executes, the result
/// is the alternative executed first (the best, or with max_index the highest index_bound)
/// with status kNotExecutable, its execution naming the failing path, point and reason. Sets
/// result->execution and candidates_verified. Does nothing for an infeasible result or a scene
/// whose paths give no orientation (HasOrientation). `progress` is called with the candidates
/// executed and their number. Deterministic.
/// @throws std::logic_error for invalid execution options.
void VerifyPlacementByExecution(const Scene& scene, double spacing,
                                const ExecutionOptions& execution, PlacementResult* result,
                                const PlacementProgress& progress = {});

}  // namespace workcell::placement
