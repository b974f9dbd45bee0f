#include "workcell/placement/scene.h"

#include "workcell/placement/objective.h"

namespace workcell::placement {

std::string_view ToString(Frame frame) {
  switch (frame) {
    case Frame::kWorld:
      return "world";
    case Frame::kWorkpiece:
      return "workpiece";
    case Frame::kRobot:
      break;
  }
  return "robot";
}

bool Scene::ContactAllowed(std::string_view a, std::string_view b) const {
  const auto is = [&](std::string_view x, std::string_view y) {
    return (a == x && b == y) || (a == y && b == x);
  };
  if (support >= 0 && is(kWorkpieceBody, obstacles[support].name)) return true;
  for (const auto& [x, y] : allowed_contacts) {
    if (is(x, y)) return true;
  }
  return false;
}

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

std::string_view ToString(Objective objective) { return ObjectiveOf(objective).name; }

std::optional<Objective> ObjectiveFromString(std::string_view s) {
  for (const ObjectiveDef& def : Objectives()) {
    if (s == def.name) return def.id;
  }
  return std::nullopt;
}

}  // namespace workcell::placement
