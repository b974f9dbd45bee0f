#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/hpa/capability_map.h"
#include "workcell/hpa/hpa.h"

namespace workcell::io {

/// The file beside hpa.json that holds its 4D capability map (hpa.json's "capability_map").
inline constexpr std::string_view kCapabilityMapFile = "hpa_cmap.bin";

/// What a capability map was computed for: enough to refuse a map of another robot, tool or
/// sampling without reading hpa.json.
struct CapabilityMapHeader {
  std::string robot;       ///< the model's name (for messages: robots are matched by chain_hash)
  std::string chain_hash;  ///< hpa::ChainHash: joint axes at q = 0 and X_BT0, so the TCP too
  Eigen::Isometry3d X_FT = Eigen::Isometry3d::Identity();  ///< the tool (TCP) in the flange F (m)
  std::vector<Eigen::Vector2d> limits;  ///< [q_min, q_max] per joint (rad), as the model has them
  std::string index;                    ///< the performance index's name ("yoshikawa")
  double cell = 0.0;                    ///< the map's cell side (m)
  int half_rows = 0;                    ///< CapabilityMap::half_rows
  int bins_per_side = 0;                ///< DirectionBins::per_side
  std::int64_t samples = 0;             ///< Monte Carlo samples it was built from
  std::uint64_t seed = 0;               ///< their generator's seed
};

/// The header of the map in `result` (which must hold one).
CapabilityMapHeader HeaderOf(const hpa::HpaResult& result);

/// One line per field of `file` that differs from `expected` ("TCP (X_FT): translation [0, 0,
/// 0.1] in the map, [0, 0, 0.2] expected"); empty when they match. Lengths and angles are
/// compared within 1e-9, the rest exactly; the robot's name is not compared.
std::vector<std::string> HeaderDifferences(const CapabilityMapHeader& file,
                                           const CapabilityMapHeader& expected);

/// The map as bytes (little-endian, one fixed layout: equal maps give equal bytes):
///   8 bytes  "WCCMAP01"
///   header   robot and chain_hash (each: uint32 length, then UTF-8 bytes, at most 4096), X_FT
///            (12 doubles: the rotation row by row, then the translation), the joint count
///            (uint32, 1 to 8) and per joint q_min, q_max (doubles, rad), index (uint32 length,
///            bytes), cell (double, m), half_rows (uint32), bins_per_side (uint32), samples
///            (int64), seed (uint64)
///   8        n, the number of cells listed (uint64): those with at least one sample
///   n x (4 + 2 B)  per cell, in increasing flat index (CapabilityMap's half, row, column): the
///            index (uint32) and its B = bins_per_side^2 values (hpa::IndexCode, uint16, 0 for
///            a bin without samples), in DirectionBins' order
///   8        FNV-1a 64 of every byte before it
/// The MH12 at 20 mm cells and 256 bins: 9,576 cells, 4.9 MB.
std::string CapabilityMapBytes(const CapabilityMapHeader& header, const hpa::CapabilityMap& map);

/// A map and its header, read back.
struct CapabilityMapFile {
  CapabilityMapHeader header;
  hpa::CapabilityMap map;
};

/// The header and map from CapabilityMapBytes' bytes, read from `path` (for messages).
/// @throws InputError naming `path` and what was expected and found: a wrong magic, a field out
///         of range, a size that is not the layout's (truncated), a checksum that differs, a
///         cell index out of the lattice or not increasing, a listed cell without a sample.
CapabilityMapFile ParseCapabilityMap(const std::string& bytes, const std::string& path);

/// ParseCapabilityMap of the file at `path`, refused unless its header matches `expected`:
/// @throws InputError naming `path`, each differing field (HeaderDifferences) and what to do.
CapabilityMapFile ReadCapabilityMap(const std::string& path, const CapabilityMapHeader& expected);

}  // namespace workcell::io
