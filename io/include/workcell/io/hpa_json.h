#pragma once

#include <string>

#include "workcell/hpa/hpa.h"
#include "workcell/placement/profile_set.h"

namespace workcell::io {

/// hpa.json (schema in the design notes; lengths in metres, no timings or dates, so equal
/// results give equal bytes). When the HPA frame H is not the base frame B (a URDF whose joint 1
/// is not B's +z axis), a top-level "X_BH": {"xyz": [m], "rpy": [deg]} gives H's pose in B.
std::string HpaJson(const hpa::HpaResult& result);

/// Reads the profile of `threshold` (as written in the file's "threshold") from an hpa.json.
/// @throws InputError naming the file and key for a missing or unreadable file, invalid JSON,
///         a missing key or wrong type, a threshold the file does not hold (the message lists the
///         ones it does), or a file without front/back half-profiles.
placement::HpaProfileSet ReadHpaProfile(const std::string& path, double threshold);

}  // namespace workcell::io
