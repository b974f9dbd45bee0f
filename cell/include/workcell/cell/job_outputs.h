#pragma once

// The files `check` and `place` write: each job's output set from its result, so that every
// front end (the command line, a binding, a study) writes the same bytes.
#include <string>

#include "workcell/cell/cell.h"
#include "workcell/io/output_files.h"
#include "workcell/placement/check.h"
#include "workcell/placement/optimizer.h"

namespace workcell::cell {

/// check.json's text: the result with the cell's settings and where each came from.
std::string CheckJson(const Cell& cell, const placement::CheckResult& result);

/// Writes check.json, check.svg and, when the paths were executed, trajectory.csv into
/// `outputs` (not committed: the caller commits the set; OutputSet::Listing names them).
/// @throws InputError naming a file that cannot be written.
void WriteCheckOutputs(const Cell& cell, const placement::CheckResult& result,
                       io::OutputSet* outputs);

/// placement.json's text: the result with the cell's settings, naming the scene file as
/// Cell::scene_path does.
std::string PlacementJson(const Cell& cell, const placement::PlacementResult& result);

/// Writes placement.json, scene.placed.yaml (its file names relative to the output folder),
/// place.svg, cell.glb and, when the result was executed, trajectory.csv into `outputs` (not
/// committed).
/// @throws InputError naming a file that cannot be written.
void WritePlaceOutputs(const Cell& cell, const placement::PlacementResult& result,
                       io::OutputSet* outputs);

}  // namespace workcell::cell
