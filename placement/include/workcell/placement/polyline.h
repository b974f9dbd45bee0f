#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

namespace workcell::placement {

/// One workpiece path (weld seam, glue bead, deburring edge): a polyline in the part frame P.
struct Polyline {
  /// "<file>:<object or layer name>", or "<file>" when the file names nothing.
  std::string name;
  /// Vertices p_PV in the part frame P (m), in path order.
  std::vector<Eigen::Vector3d> points_P;
  /// True when the last vertex joins the first (DXF closed flag, or an OBJ loop).
  bool closed = false;
};

/// The points of `polyline` with every segment (including the closing one of a closed polyline)
/// subdivided so that consecutive points are at most `max_spacing` apart (m); the vertices are
/// always among the points, in order, each once.
/// @throws InputError naming the path and the segment when a segment would need more than
///         10,000,000 points; std::logic_error unless max_spacing is finite and > 0.
std::vector<Eigen::Vector3d> Densify(const Polyline& polyline, double max_spacing);

}  // namespace workcell::placement
