#include "workcell/placement/objective.h"

#include <array>
#include <cstdio>
#include <stdexcept>

namespace workcell::placement {
namespace {

constexpr std::array<ObjectiveDef, 3> kObjectives = {{
    {Objective::kMaxMargin, "max_margin",
     "the smallest margin of the path points inside the HPA region, maximised",
     [](const ObjectiveInputs& in) { return -in.min_margin; },
     [](const ObjectiveInputs& in) { return in.min_margin; }, false, 1000.0, 1, "mm"},
    {Objective::kMaxIndex, "max_index",
     "the smallest index along the paths (the performance map's, then the executed one), "
     "maximised",
     [](const ObjectiveInputs& in) { return -in.min_index; },
     [](const ObjectiveInputs& in) { return in.min_index; }, true, 1.0, 3, "of index_max"},
    {Objective::kMinDisplacement, "min_displacement",
     "the distance from the scene's own poses (a yaw radian counts as 0.5 m), minimised",
     [](const ObjectiveInputs& in) { return in.displacement; },
     [](const ObjectiveInputs& in) { return in.displacement; }, false, 1.0, 3, "m"},
}};

}  // namespace

std::string ObjectiveDef::Format(double value) const {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f %s", print_decimals, print_scale * value,
                std::string(unit).c_str());
  return text;
}

std::span<const ObjectiveDef> Objectives() { return kObjectives; }

const ObjectiveDef& ObjectiveOf(Objective objective) {
  for (const ObjectiveDef& def : kObjectives) {
    if (def.id == objective) return def;
  }
  throw std::logic_error("ObjectiveOf: an Objective without a row");
}

}  // namespace workcell::placement
