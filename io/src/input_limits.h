#pragma once

// Bounds on finite-but-absurd values that more than one reader checks ("What a run may ask for"
// in docs/commands.md), written once so that the model file and the scene cannot disagree.
namespace workcell::io {

/// The longest length a robot may have (m): a DH row's a or d, a model file's flange or tool
/// offset, a scene's TCP from the flange (`robot.tool`). The largest arms reach about 4 m.
constexpr double kMaxRobotLength = 20.0;

}  // namespace workcell::io
