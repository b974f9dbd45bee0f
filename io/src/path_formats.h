#pragma once

// The path readers behind io::LoadPaths (path_file.h), one file per format, and the text helpers
// they share. Private to workcell::io.
#include <assimp/Importer.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/placement/polyline.h"

namespace workcell::io::internal {

/// `text` quoted for an error message: at most 60 characters, control bytes and non-ASCII bytes
/// shown as '?' so that a binary file read by mistake cannot garble the terminal.
std::string Quote(std::string_view text);

/// `text` without leading and trailing blanks (space, tab, CR, LF).
std::string_view Trim(std::string_view text);

enum class NumberStatus { kOk, kNotANumber, kNotFinite };

/// Parses all of `text` (already trimmed) as a double. std::from_chars ignores the locale and
/// reports partial parses, which std::stod and atof do not. It accepts "inf" and "nan", which
/// come back as kNotFinite, as does a value outside the double range.
NumberStatus ParseDouble(std::string_view text, double* value);

/// Whether all of `text` is a decimal integer (a leading '+' allowed).
bool ParseInt(std::string_view text);

/// Drops the repeated first vertex of a polyline that is closed by repeating it, so that every
/// vertex appears once and the closing segment is implied by `closed`.
void DropRepeatedStart(placement::Polyline* polyline);

/// CSV: one polyline, `x,y,z` rows (path_csv.cc).
std::vector<placement::Polyline> LoadCsvPaths(const std::string& path, double length_scale);

/// DXF through dxflib: LINE, LWPOLYLINE and POLYLINE entities (path_dxf.cc).
std::vector<placement::Polyline> LoadDxfPaths(const std::string& path, double length_scale);

/// Any mesh format assimp reads: its line elements chained into polylines (path_assimp.cc).
/// `importer` has already accepted the extension.
std::vector<placement::Polyline> LoadAssimpPaths(Assimp::Importer& importer,
                                                 const std::string& path, double length_scale);

}  // namespace workcell::io::internal
