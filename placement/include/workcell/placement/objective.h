#pragma once
// The placement objectives, one row each: the name a scene gives, what it measures, the value the
// search minimises, the value placement.json reports and how it is printed. The search, the
// candidates' execution, the reports and the figures ask the row, so that an objective is added
// in objective.cc (and its name in placement.objective's words, which a test holds to the rows).
#include <span>
#include <string>
#include <string_view>

#include "workcell/placement/scene.h"

namespace workcell::placement {

/// What an objective is computed from at one pose of the search: the smallest margin of the
/// path points in the region (m), the smallest performance-map value along the paths (fraction
/// of index_max), and the weighted distance from the scene's own poses (m; a yaw radian counts
/// as kYawMetres).
struct ObjectiveInputs {
  double min_margin = 0.0;
  double min_index = 0.0;
  double displacement = 0.0;
};

/// A yaw radian's weight in the displacement (m per rad).
inline constexpr double kYawMetres = 0.5;

/// One objective.
struct ObjectiveDef {
  Objective id;
  std::string_view name;      ///< as `placement.objective` gives it
  std::string_view measures;  ///< one line, for the docs
  /// The value the search minimises.
  double (*minimised)(const ObjectiveInputs&);
  /// PlacementResult::value: the quantity itself (a margin in m, an index fraction, a
  /// displacement in m).
  double (*reported)(const ObjectiveInputs&);
  /// The executed worst index decides among the candidates (each is executed against the best
  /// so far), not the search's own value.
  bool executed_index_decides;
  double print_scale;     ///< the reported value times this is printed ...
  int print_decimals;     ///< ... with these decimals ...
  std::string_view unit;  ///< ... and this unit: "mm", "of index_max", "m"

  /// "604.3 mm", "0.838 of index_max", "0.460 m": `value` as the summary line prints it.
  std::string Format(double value) const;
};

/// Every objective, in the order of the Objective enum.
std::span<const ObjectiveDef> Objectives();

/// The row of `objective`.
const ObjectiveDef& ObjectiveOf(Objective objective);

}  // namespace workcell::placement
