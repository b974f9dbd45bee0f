#include "workcell/placement/profile_set.h"

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"

namespace workcell::placement {

Loops SmoothedLoops(const std::vector<hpa::HpaLoop>& loops) {
  Loops out;
  for (const hpa::HpaLoop& loop : loops) out.push_back(loop.smoothed);
  return out;
}

HpaProfileSet ProfileSetFromResult(const hpa::HpaResult& result, double threshold) {
  const hpa::HpaProfile* profile = hpa::FindProfile(result, threshold);
  // A process HPA is the region: its profile at the same threshold (the same h).
  if (profile != nullptr && result.process.has_value()) {
    profile = &result.process->profiles[profile - result.profiles.data()];
  }
  if (profile == nullptr) {
    std::string available;
    for (const hpa::HpaProfile& p : result.profiles) {
      available += (available.empty() ? "" : ", ") + FormatShortest(p.threshold);
    }
    throw InputError("hpa: no profile for threshold " + FormatShortest(threshold) +
                     " (computed: " + available + ")");
  }
  HpaProfileSet set;
  set.robot = result.robot;
  set.threshold = profile->threshold;
  set.h = profile->h;
  set.cell = result.options.cell;
  set.index_max = result.index_max;
  set.folded = SmoothedLoops(profile->loops);
  set.front = SmoothedLoops(profile->front);
  set.back = SmoothedLoops(profile->back);
  // The process HPA's own grid when it was computed here; one read back from hpa.json has only
  // the unconditioned map beside it (hpa_map.bin), whose cell maxima bound the process's.
  if (result.process.has_value() && result.process->grid.n_r() > 0) {
    set.grid = result.process->grid;
  } else if (result.has_grid()) {
    set.grid = result.grid;
  }
  set.tool_cone = result.options.tool_cone;
  set.capability = result.capability;
  return set;
}

}  // namespace workcell::placement
