#pragma once

#include <string>

#include "workcell/hpa/hpa.h"

namespace workcell::io {

/// File-name label of a threshold: boundary_h<label>.csv, e.g. "0.5".
std::string ThresholdLabel(double threshold);

/// Writes hpa.json, hpa.svg and one boundary_h<h>.csv per threshold into `dir`, creating it.
/// @throws InputError if the directory cannot be created or a file cannot be written.
void WriteHpaOutputs(const hpa::HpaResult& result, const std::string& dir);

}  // namespace workcell::io
