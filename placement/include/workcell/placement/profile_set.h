#pragma once

#include <optional>
#include <string>
#include <vector>

#include "workcell/hpa/grid.h"
#include "workcell/hpa/hpa.h"
#include "workcell/placement/region.h"

namespace workcell::placement {

/// One threshold's profiles, as a region needs them.
struct HpaProfileSet {
  std::string robot;
  double threshold = 0.0;
  double h = 0.0;     ///< absolute threshold applied
  double cell = 0.0;  ///< grid cell of the computation (m)
  double index_max = 0.0;
  Loops folded;  ///< the paper's profile (front and back folded onto r >= 0)
  Loops front;
  Loops back;
  /// The performance map (per cell the largest index value) when the HPA was computed here;
  /// absent when read from an hpa.json, which does not store it.
  std::optional<hpa::PerformanceGrid> grid;
  /// The process orientation when the profiles are a process HPA (hpa::ProcessHpa: the samples
  /// whose tool axis lies in this cone, at the same h); none for the paper's HPA.
  std::optional<hpa::ToolCone> tool_cone;
  /// The 4D capability map (hpa::CapabilityMap) when the HPA holds one: place uses it to keep
  /// the paths' tool axes where the robot reaches them with index >= the process's min_index.
  std::optional<hpa::CapabilityMap> capability;
};

/// The smoothed polygons of loops, largest first.
Loops SmoothedLoops(const std::vector<hpa::HpaLoop>& loops);

/// The profile set of `threshold` from a computed result.
/// @throws InputError when the result has no such threshold (listing those it has).
HpaProfileSet ProfileSetFromResult(const hpa::HpaResult& result, double threshold);

}  // namespace workcell::placement
