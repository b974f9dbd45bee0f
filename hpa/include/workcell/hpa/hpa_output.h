#pragma once

#include <string>

#include "workcell/hpa/hpa.h"

namespace workcell::hpa {

/// hpa.json (schema in the design notes; lengths in metres, no timings or dates, so equal
/// results give equal bytes). When the HPA frame H is not the base frame B (a URDF whose joint 1
/// is not B's +z axis), a top-level "X_BH": {"xyz": [m], "rpy": [deg]} gives H's pose in B.
std::string HpaJson(const HpaResult& result);

/// One profile's boundaries as CSV: `loop,kind,index,r,z` rows, kind rough or smoothed (m).
std::string BoundaryCsv(const HpaProfile& profile);

/// hpa.svg: the coloured cells (by largest index value), the rough and smoothed boundary of each
/// threshold, axes in metres with labels, and a legend.
std::string HpaSvg(const HpaResult& result);

/// File-name label of a threshold: boundary_h<label>.csv, e.g. "0.5".
std::string ThresholdLabel(double threshold);

/// Writes hpa.json, hpa.svg and one boundary_h<h>.csv per threshold into `dir`, creating it.
/// @throws InputError if the directory cannot be created or a file cannot be written.
void WriteHpaOutputs(const HpaResult& result, const std::string& dir);

}  // namespace workcell::hpa
