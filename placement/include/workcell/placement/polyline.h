#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace workcell::placement {

/// One workpiece path (weld seam, glue bead, deburring edge): a polyline in the part frame P.
struct Polyline {
  /// "<file>:<object or layer name>", or "<file>" when the file names nothing.
  std::string name;
  /// Vertices p_PV in the part frame P (m), in path order.
  std::vector<Eigen::Vector3d> points_P;
  /// True when the last vertex joins the first (DXF closed flag, or an OBJ loop).
  bool closed = false;
  /// Optional per-vertex tool axes a_PV (unit, in P; CSV rows x,y,z,ax,ay,az): empty, or one
  /// per vertex of points_P.
  std::vector<Eigen::Vector3d> axes_P;
};

/// The points of `polyline` with every segment (including the closing one of a closed polyline)
/// subdivided so that consecutive points are at most `max_spacing` apart (m); the vertices are
/// always among the points, in order, each once.
/// @throws InputError naming the path and the segment when a segment would need more than
///         10,000,000 points; std::logic_error unless max_spacing is finite and > 0.
std::vector<Eigen::Vector3d> Densify(const Polyline& polyline, double max_spacing);

/// How many points Densify returns, without making them. Same throws as Densify.
std::size_t DensifiedSize(const Polyline& polyline, double max_spacing);

/// The per-point tool axes at the points Densify returns (same count and order): between two
/// vertices the axis is interpolated linearly and normalised (a vertex's own axis at a vertex).
/// Empty when the polyline has no axes_P. Same throws as Densify; std::logic_error when axes_P
/// is neither empty nor one per vertex.
std::vector<Eigen::Vector3d> DensifyAxes(const Polyline& polyline, double max_spacing);

}  // namespace workcell::placement
