#pragma once

#include "workcell/cell/cell.h"

namespace CLI {
class App;
}

namespace workcell::cli {

/// The flags of `check` and `place` that stand for the scene's hpa: and (with `placement`)
/// placement: keys, one for each declared setting with a flag (io/scene_settings.h), spelled as
/// `overrides->flags` renames them, into `overrides->values`; and --process-hpa. Lengths in
/// metres.
void AddCellOptions(CLI::App* command, cell::CellOverrides* overrides, bool placement);

}  // namespace workcell::cli
