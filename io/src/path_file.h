#pragma once

#include <string>
#include <vector>

#include "workcell/placement/polyline.h"

namespace workcell::io {

/// Reads every polyline of one path file, in P, lengths multiplied by `length_scale` (file units
/// to metres). The format follows the extension:
/// - `.csv`: one polyline, one `x,y,z` row per vertex, or `x,y,z,ax,ay,az` rows with a tool axis
///   per vertex (Polyline::axes_P, normalised; every row with as many numbers as the first); a
///   first row that is not numeric is a header;
///   blank lines are skipped.
/// - `.dxf`: dxflib; LINE, LWPOLYLINE (with its elevation) and 3D POLYLINE entities, closed flags
///   honoured; each entity is a polyline named by its layer.
/// - anything else: assimp; the line elements (OBJ `l`, 2-index faces) of every mesh, chained
///   into polylines where consecutive segments share a vertex, node transforms applied, named by
///   the mesh's object (or node) name.
/// @throws InputError naming the file and the place (line, entity, mesh) for a missing or
///         unreadable file, bytes that are no mesh, a file with no paths, a CSV row that is not
///         three or six numbers (or not as many as the first row), a zero tool axis, a non-finite
///         number, or an extension nobody reads.
std::vector<placement::Polyline> LoadPaths(const std::string& path, double length_scale);

}  // namespace workcell::io
