#pragma once

#include "workcell/cell/cell.h"

namespace CLI {
class App;
}

namespace workcell::cli {

/// The flags of `check` and `place` that stand for the scene's HPA and placement keys, into
/// `overrides` (std::nullopt when not given): --threshold, --samples, --cell and the HPA seed
/// (`hpa_seed_flag`: check's --seed, place's --hpa-seed); with `placement`, --margin and
/// --clearance. Lengths in metres.
void AddCellOptions(CLI::App* command, cell::CellOverrides* overrides, bool placement);

}  // namespace workcell::cli
