#pragma once

#include <string>

#include "workcell/hpa/hpa.h"
#include "workcell/io/output_files.h"

namespace workcell::io {

/// File-name label of a threshold: boundary_h<label>.csv, e.g. "0.5".
std::string ThresholdLabel(double threshold);

/// Writes hpa.json, hpa.svg and one boundary_h<h>.csv per threshold into `set` (not committed).
/// @throws InputError if a file cannot be written.
void WriteHpaOutputs(const hpa::HpaResult& result, OutputSet* set);

}  // namespace workcell::io
