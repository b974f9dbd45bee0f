#include "cell_options.h"

#include <cmath>
#include <limits>
#include <string>

#include "command_line.h"
#include "workcell/io/scene_settings.h"

namespace workcell::cli {
namespace {

// The flag of one declared setting, into overrides->values: a whole number within its bounds,
// or any number (the bounds are the scene key's, checked with the scene).
void AddSettingFlag(CLI::App* command, const io::Setting& s, cell::CellOverrides* o) {
  const std::string flag = o->FlagOf(s);
  const std::string help = std::string(s.doc) + (s.kind == io::SettingKind::kLength ? ", m" : "") +
                           " (default: the scene's " + s.Name() +
                           (s.computed_only ? "; a computed HPA only)" : ")");
  const std::string name = s.Name();
  if (s.kind == io::SettingKind::kWhole) {
    // A cap the messages do not state is left to the options' own check.
    const std::int64_t max = std::isfinite(s.max) && s.stated_max
                                 ? static_cast<std::int64_t>(s.max)
                                 : std::numeric_limits<std::int64_t>::max();
    AddWholeNumber(
        command, flag, static_cast<std::int64_t>(s.min), max,
        [o, name](std::int64_t v) { o->values[name] = static_cast<double>(v); },
        std::string(s.metavar), help);
  } else {
    AddNumber(
        command, flag, [o, name](double v) { o->values[name] = v; }, std::string(s.metavar), help);
  }
}

}  // namespace

void AddCellOptions(CLI::App* command, cell::CellOverrides* o, bool placement) {
  io::ForEachSetting(
      [&](const io::Setting& s) {
        if (!s.flag.empty() && s.section == io::kHpaThreshold.section)
          AddSettingFlag(command, s, o);
      },
      /*with_placement=*/false);
  AddFlag(command, "--process-hpa", &o->process_hpa,
          "the region: the process HPA of the cone the scene's process: gives (its "
          "tool_axis, a fixed direction along joint 1's axis, within tilt + |travel_angle|), as "
          "hpa.tool_axis and hpa.tilt would (a computed HPA only)");
  if (!placement) return;
  io::ForEachSetting([&](const io::Setting& s) {
    if (!s.flag.empty() && s.section == io::kPlacementMargin.section) AddSettingFlag(command, s, o);
  });
}

}  // namespace workcell::cli
