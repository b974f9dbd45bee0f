// libFuzzer harness of the hpa.json reader: io::ReadHpaProfile(path, 0.5), as a scene's
// `hpa: {file: ..., threshold: 0.5}` reads it. A profile set the region and the check cannot use
// (a cell that is not > 0, a non-finite point) is a finding.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "workcell/io/hpa_json.h"

namespace {

void RequireUsableLoops(const workcell::placement::Loops& loops, const char* what) {
  for (const auto& loop : loops) {
    for (const auto& p : loop) {
      if (!p.allFinite())
        workcell::fuzz::Broken(std::string("hpa.json: non-finite point in ") + what);
    }
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = workcell::fuzz;
  const std::string path = fuzz::WriteInput(data, size, "hpa.json");
  fuzz::ExpectOnlyInputErrors([&] {
    const workcell::placement::HpaProfileSet set = workcell::io::ReadHpaProfile(path, 0.5);
    if (!(set.cell > 0.0) || !std::isfinite(set.cell)) fuzz::Broken("hpa.json: cell is not > 0");
    if (!std::isfinite(set.h) || !std::isfinite(set.index_max))
      fuzz::Broken("hpa.json: h, index_max");
    RequireUsableLoops(set.folded, "smoothed");
    RequireUsableLoops(set.front, "front");
    RequireUsableLoops(set.back, "back");
  });
  return 0;
}
