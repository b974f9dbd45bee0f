#include "workcell/io/hpa_outputs.h"

#include <filesystem>

#include "workcell/common/number_format.h"
#include "workcell/io/figures.h"
#include "workcell/io/hpa_json.h"
#include "workcell/io/output_files.h"
#include "workcell/io/reports.h"

namespace workcell::io {

std::string ThresholdLabel(double threshold) { return FormatShortest(threshold); }

void WriteHpaOutputs(const hpa::HpaResult& result, const std::string& dir) {
  const std::filesystem::path out = io::PrepareOutputDir(dir);
  io::WriteTextFile(out / "hpa.json", HpaJson(result));
  io::WriteTextFile(out / "hpa.svg", HpaSvg(result));
  for (const hpa::HpaProfile& profile : result.profiles) {
    io::WriteTextFile(out / ("boundary_h" + ThresholdLabel(profile.threshold) + ".csv"),
              BoundaryCsv(profile));
  }
}

}  // namespace workcell::io
