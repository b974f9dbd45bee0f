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

/// Reads every polyline of one path file, in P, lengths multiplied by `length_scale` (file units
/// to metres). The format follows the extension:
/// - `.csv`: one polyline, one `x,y,z` row per vertex; a first row that is not numeric is a header;
///   blank lines are skipped.
/// - `.dxf`: dxflib; LINE, LWPOLYLINE (with its elevation) and 3D POLYLINE entities, closed flags
///   honoured; each entity is a polyline named by its layer.
/// - anything else: assimp; the line elements (OBJ `l`, 2-index faces) of every mesh, chained
///   into polylines where consecutive segments share a vertex, node transforms applied, named by
///   the mesh's object (or node) name.
/// @throws InputError naming the file and the place (line, entity, mesh) for a missing or
///         unreadable file, bytes that are no mesh, a file with no paths, a CSV row that is not
///         three numbers, a non-finite number, or an extension nobody reads.
std::vector<Polyline> LoadPaths(const std::string& path, double length_scale);

/// The points of `polyline` with every segment (including the closing one of a closed polyline)
/// subdivided so that consecutive points are at most `max_spacing` apart (m); the vertices are
/// always among the points, in order, each once.
std::vector<Eigen::Vector3d> Densify(const Polyline& polyline, double max_spacing);

}  // namespace workcell::placement
