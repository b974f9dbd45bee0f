#include "cell_options.h"

#include <limits>

#include "command_line.h"

namespace workcell::cli {

void AddCellOptions(CLI::App* command, cell::CellOverrides* o, bool placement) {
  AddNumber(command, "--threshold", &o->threshold, "H",
            "the HPA threshold (default: the scene's hpa.threshold)");
  AddWholeNumber(command, "--samples", &o->samples, 1, std::numeric_limits<std::int64_t>::max(),
                 "N", "Monte Carlo joint samples of a computed HPA (default: hpa.samples)");
  AddNumber(command, "--cell", &o->cell, "M",
            "grid cell side of a computed HPA, m (default: hpa.cell)");
  AddWholeNumber(command, o->hpa_seed_flag, &o->hpa_seed, 0, cell::kMaxSceneSeed, "S",
                 "seed of a computed HPA's sampling (default: hpa.seed)");
  AddFlag(command, "--process-hpa", &o->process_hpa,
          "the region: the process HPA of the cone the scene's process: gives (its "
          "tool_axis, a fixed direction along joint 1's axis, within tilt + |travel_angle|), as "
          "hpa.tool_axis and hpa.tilt would (a computed HPA only)");
  if (!placement) return;
  AddNumber(command, "--margin", &o->margin, "M",
            "least margin of every path point inside the region, m (default: placement.margin)");
  AddNumber(command, "--clearance", &o->clearance, "M",
            "least distance between bodies, m (default: placement.clearance)");
}

}  // namespace workcell::cli
