#pragma once

#include <string>

#include "workcell/hpa/robot_model.h"

namespace workcell::hpa {

/// Reads a robot model file (YAML, schema in the design notes): `name`, `units`, `convention`
/// (`modified_dh` | `standard_dh`), `joints` (a, alpha, d, offset, min, max per row), optional
/// `tool` pose and `links` capsules. Lengths and angles are converted to SI here, once.
/// Units default to metres and degrees when the file says nothing.
/// @throws InputError naming the file, the key and line, what was expected and what was found,
///         for a missing or unreadable file, bad YAML, a missing or unknown key, a wrong type,
///         a non-finite number, min > max, an unknown unit or convention.
RobotModel LoadRobotModel(const std::string& path);

/// Throws InputError unless `model` is a 6R arm, as the HPA method and `fk` need.
void RequireSixJoints(const RobotModel& model);

}  // namespace workcell::hpa
