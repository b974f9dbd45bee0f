#include "workcell/io/scene_settings.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include "workcell/common/number_format.h"

namespace workcell::io {
namespace {

// A setting's default as the docs give it, read off a default-constructed section.
struct DefaultText {
  std::string section_rows;
  template <typename T>
  void Visit(const Setting& s, T* field) {
    std::string value;
    if constexpr (std::is_enum_v<T>) {
      value = std::string(SettingWords<T>::Name(*field));
    } else {
      value = FormatNumber(static_cast<double>(*field));
    }
    if (!s.default_text.empty()) value = std::string(s.default_text);
    // "whole number from 1 to 10000000000", "length > 0", "one of: tls or ols".
    const std::string type =
        s.kind == SettingKind::kWord ? "one of: " + std::string(s.words) : s.Expected().substr(2);
    section_rows += "| `" + s.Name() + "` | " + type + " | " +
                    (s.kind == SettingKind::kLength ? "m" : "") + " | " + value + " | " +
                    std::string(s.doc) +
                    (s.flag.empty() ? "" : " (flag `" + std::string(s.flag) + "`)") +
                    (s.computed_only ? "; a computed HPA only" : "") + " |\n";
  }
};

}  // namespace

std::string Setting::Name() const { return std::string(section) + "." + std::string(key); }

std::string Setting::Expected() const {
  switch (kind) {
    case SettingKind::kWord:
      return std::string(words);
    case SettingKind::kWhole:
      return std::isfinite(max) && stated_max ? "a whole number from " + FormatNumber(min) + " to " +
                                      FormatNumber(max)
                                : "a whole number >= " + FormatNumber(min);
    case SettingKind::kLength:
      if (above) return "a length > " + FormatNumber(min);
      return std::isfinite(min) ? "a length >= " + FormatNumber(min) : "a length";
    case SettingKind::kNumber:
      break;
  }
  return "a number";
}

bool Setting::Accepts(double value) const {
  if (!std::isfinite(value)) return false;
  if (kind == SettingKind::kWhole && value != std::floor(value)) return false;
  if (above ? !(value > min) : !(value >= min)) return false;
  return value <= max;
}

std::string SceneSettingsMarkdown() {
  placement::Scene scene;
  std::string text;
  for (int section = 0; section < 2; ++section) {
    DefaultText rows;
    if (section == 0) {
      VisitHpaSettings(&scene.hpa, &rows);
    } else {
      VisitPlacementSettings(&scene.placement, &rows);
    }
    text += std::string(section == 0 ? "`hpa:`" : "`placement:`") + "\n\n" +
            "| key | type | unit | default | meaning |\n|---|---|---|---|---|\n" +
            rows.section_rows + (section == 0 ? "\n" : "");
  }
  return text;
}

}  // namespace workcell::io
