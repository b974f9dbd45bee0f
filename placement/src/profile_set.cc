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
  if (result.has_grid()) set.grid = result.grid;
  return set;
}

}  // namespace workcell::placement
