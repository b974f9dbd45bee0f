#pragma once

#include <Eigen/Core>
#include <numbers>
#include <optional>
#include <utility>

namespace workcell::placement {

/// Where a process points the tool centre point's z axis (the torch, nozzle or spindle axis).
struct ToolAxis {
  enum class Kind {
    kNone,       ///< no orientation given: execution is not checked (unless per-point axes)
    kDirection,  ///< a fixed direction in the part frame P
    kNormal,     ///< into the workpiece mesh's surface at each point (face normal on a face, the
                 ///< mean of the adjacent faces' normals on an edge)
  };
  Kind kind = Kind::kNone;
  /// Unit direction in P (kDirection).
  Eigen::Vector3d direction_P = -Eigen::Vector3d::UnitZ();
};

/// The process orientation and its tolerances for one path (scene `process:` with the path
/// entry's overrides), SI units: angles in radians, the index as a fraction of index_max.
/// Plain data: io/ reads it, placement/execution.h uses it.
struct ProcessSettings {
  /// `tool_axis`: [x, y, z] in P, or `normal`. Per-point axes of a CSV path take precedence.
  ToolAxis tool_axis;
  /// `travel_angle` (rad): the axis tilted in the plane of the axis and the path direction,
  /// towards the travel direction (push) when > 0, away from it (drag) when < 0. Default 0.
  double travel_angle = 0.0;
  /// `tilt` (rad): half-angle of the cone about the (travel-tilted) axis in which the TCP z axis
  /// may lie, in [0, pi/2). Default 0: the axis exactly.
  double tilt = 0.0;
  /// `spin` (rad): the TCP x axis's angle about the tool axis, measured from the path direction
  /// (projected normal to the axis), within [min, max]; absent (`free`, the default): any.
  std::optional<std::pair<double, double>> spin;
  /// `min_index`: the fraction of index_max every executed point must reach; absent: the HPA
  /// threshold (relative).
  std::optional<double> min_index;
  /// `max_joint_step` (rad): the largest move of any joint between consecutive path points.
  /// Default 20 deg.
  double max_joint_step = 20.0 * std::numbers::pi / 180.0;
};

}  // namespace workcell::placement
