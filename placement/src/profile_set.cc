#include "workcell/placement/profile_set.h"

#include <algorithm>
#include <cmath>

#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"

namespace workcell::placement {
namespace {

bool SameThreshold(double a, double b) { return std::abs(a - b) <= 1e-12 * std::max(1.0, b); }

}  // namespace

Loops SmoothedLoops(const std::vector<hpa::HpaLoop>& loops) {
  Loops out;
  for (const hpa::HpaLoop& loop : loops) out.push_back(loop.smoothed);
  return out;
}

HpaProfileSet ProfileSetFromResult(const hpa::HpaResult& result, double threshold) {
  std::string available;
  for (const hpa::HpaProfile& profile : result.profiles) {
    if (SameThreshold(profile.threshold, threshold)) {
      HpaProfileSet set;
      set.robot = result.robot;
      set.threshold = profile.threshold;
      set.h = profile.h;
      set.cell = result.options.cell;
      set.index_max = result.index_max;
      set.folded = SmoothedLoops(profile.loops);
      set.front = SmoothedLoops(profile.front);
      set.back = SmoothedLoops(profile.back);
      set.grid = result.grid;
      return set;
    }
    available += (available.empty() ? "" : ", ") + FormatShortest(profile.threshold);
  }
  throw InputError("hpa: no profile for threshold " + FormatShortest(threshold) +
                   " (computed: " + available + ")");
}

}  // namespace workcell::placement
