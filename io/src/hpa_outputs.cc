#include "workcell/io/hpa_outputs.h"

#include <filesystem>

#include "capability_map_file.h"
#include "performance_map.h"
#include "workcell/common/number_format.h"
#include "workcell/io/figures.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/output_files.h"
#include "workcell/io/reports.h"

namespace workcell::io {

std::string ThresholdLabel(double threshold) { return FormatShortest(threshold); }

void WriteHpaOutputs(const hpa::HpaResult& result, OutputSet* set) {
  set->Write("hpa.json", HpaJson(result));
  // hpa.json names it and holds its size and checksum (PerformanceMapBytes).
  if (result.has_grid())
    set->Write(std::string(kPerformanceMapFile), PerformanceMapBytes(result.grid));
  if (result.capability.has_value()) {
    set->Write(std::string(kCapabilityMapFile),
               CapabilityMapBytes(HeaderOf(result), *result.capability));
  }
  set->Write("hpa.svg", HpaSvg(result));
  for (const hpa::HpaProfile& profile : result.profiles) {
    set->Write("boundary_h" + ThresholdLabel(profile.threshold) + ".csv", BoundaryCsv(profile));
  }
}

}  // namespace workcell::io
