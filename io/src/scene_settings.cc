#include "workcell/io/scene_settings.h"

#include <cmath>
#include <cstdint>
#include <optional>
#include <string>
#include <type_traits>

#include "workcell/common/number_format.h"
#include "workcell/placement/objective.h"

namespace workcell::io {
namespace {

// A setting's default as the docs give it, read off a default-constructed section.
struct DefaultText {
  std::string section_rows;
  template <typename T>
  void Visit(const Setting& s, T* field) {
    const std::string value = DefaultValueText(s, *field);
    // "whole number from 1 to 10000000000", "length > 0", "one of: tls or ols".
    const std::string expected = s.Expected();
    const std::string type = s.kind == SettingKind::kWord ? "one of: " + std::string(s.words)
                                                          : expected.substr(expected.find(' ') + 1);
    const char* unit = s.kind == SettingKind::kLength  ? "m"
                       : s.kind == SettingKind::kAngle ? "deg"
                                                       : "";
    section_rows += "| `" + s.Name() + "` | " + type + " | " + unit + " | " + value + " | " +
                    std::string(s.doc) +
                    (s.flag.empty() ? "" : " (flag `" + std::string(s.flag) + "`)") +
                    (s.computed_only ? "; a computed HPA only" : "") + " |\n";
  }
};

}  // namespace

std::string SceneSettingsMarkdown() {
  placement::Scene scene;
  std::string text;
  const char* titles[] = {"`hpa:`", "`process:` (and each path of `workpiece.paths`, for itself)",
                          "`placement:`"};
  for (int section = 0; section < 3; ++section) {
    DefaultText rows;
    if (section == 0) VisitHpaSettings(&scene.hpa, &rows);
    if (section == 1) VisitProcessSettings(&scene.process, &rows);
    if (section == 2) VisitPlacementSettings(&scene.placement, &rows);
    text += std::string(section > 0 ? "\n" : "") + titles[section] + "\n\n" +
            "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n" +
            rows.section_rows;
  }
  text +=
      "\n`placement.objective` (placement/objective.h, a row each)\n\n"
      "| objective | what it measures | printed in |\n|---|---|---|\n";
  for (const placement::ObjectiveDef& def : placement::Objectives()) {
    text += "| `" + std::string(def.name) + "` | " + std::string(def.measures) + " | " +
            std::string(def.unit) + " |\n";
  }
  return text;
}

}  // namespace workcell::io
