#pragma once

#include <string>

#include "workcell/hpa/hpa.h"
#include "workcell/placement/profile_set.h"

namespace workcell::io {

/// hpa.json (schema in the design notes; lengths in metres, no timings or dates, so equal
/// results give equal bytes). When the HPA frame H is not the base frame B (a URDF whose joint 1
/// is not B's +z axis), a top-level "X_BH": {"xyz": [m], "rpy": [deg]} gives H's pose in B.
/// Strings are written as valid UTF-8 (an ill-formed byte of a robot name becomes U+FFFD).
/// "chain" records result.chain; with a grid (has_grid()), "performance_map" names
/// kPerformanceMapFile with the size and checksum of PerformanceMapBytes(result.grid), which the
/// caller writes beside (WriteHpaOutputs does).
std::string HpaJson(const hpa::HpaResult& result);

/// Reads an hpa.json back into the result HpaJson wrote it from: robot, options (samples, seed,
/// cell, lists, index, threshold_mode, fit, kernel and the thresholds, in the profiles' order),
/// index_max, X_BH, joint1_sense and every profile with its loops (rough and smoothed, areas)
/// and front/back half-profiles, so that HpaJson(ReadHpaJson(file)) gives the file's bytes.
/// The chain record ("chain", required: a file without it predates it and is refused, saying to
/// compute it again), each profile's coverage, and, when the file has a "performance_map", the
/// grid from that file beside it (its size and FNV-1a checksum must match).
/// What the file does not hold is left empty: `grid` without a performance_map (has_grid() is
/// false), options.threads (0),
/// each loop's `guarded` count (0) and the `lists` of every loop after the first (0). Optional
/// keys: fit and kernel (default tls, fast), X_BH (identity), joint1_sense (+1), and status,
/// loops, lists_used and other_loops (a profile of one loop, or none when rough and smoothed are
/// empty). Values are as written: lengths in m, X_BH's rpy in degrees.
/// @throws InputError naming the file, and the key where there is one, for a missing or
///         unreadable file or a directory, invalid JSON (truncated, say), nesting deeper than any
///         hpa.json, a missing key, a value of the wrong type or out of range, a profile
///         without front/back half-profiles or a file without "chain" (files older than them),
///         a performance map that is missing, not the one written with the file, or broken.
hpa::HpaResult ReadHpaJson(const std::string& path);

/// The profile set of `threshold` (as written in the file's "threshold") of an hpa.json:
/// ReadHpaJson, then placement::ProfileSetFromResult; the set has the performance grid when the
/// file has its map.
/// @throws InputError as ReadHpaJson does, or naming the file when it holds no profile of
///         `threshold` (the message lists the thresholds it holds).
placement::HpaProfileSet ReadHpaProfile(const std::string& path, double threshold);

/// ReadHpaProfile on a result already read from the hpa.json at `path` (named in messages).
/// @throws InputError naming `path` when `result` holds no profile of `threshold`.
placement::HpaProfileSet ReadHpaProfile(const hpa::HpaResult& result, const std::string& path,
                                        double threshold);

}  // namespace workcell::io
