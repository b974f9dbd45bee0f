#include "workcell/placement/scene.h"

namespace workcell::placement {

std::string_view ToString(Vary vary) {
  switch (vary) {
    case Vary::kWorkpiece:
      return "workpiece";
    case Vary::kBase:
      return "base";
    case Vary::kBoth:
      break;
  }
  return "both";
}

std::optional<Vary> VaryFromString(std::string_view s) {
  for (Vary v : {Vary::kWorkpiece, Vary::kBase, Vary::kBoth}) {
    if (s == ToString(v)) return v;
  }
  return std::nullopt;
}

std::string_view ToString(Objective objective) {
  switch (objective) {
    case Objective::kMaxMargin:
      return "max_margin";
    case Objective::kMaxIndex:
      return "max_index";
    case Objective::kMinDisplacement:
      break;
  }
  return "min_displacement";
}

std::optional<Objective> ObjectiveFromString(std::string_view s) {
  for (Objective o : {Objective::kMaxMargin, Objective::kMaxIndex, Objective::kMinDisplacement}) {
    if (s == ToString(o)) return o;
  }
  return std::nullopt;
}

}  // namespace workcell::placement
