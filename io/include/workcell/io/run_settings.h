#pragma once

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace workcell::io {

/// One setting a run of `check` or `place` used and where it came from, so that check.json,
/// placement.json and scene.placed.yaml say how their result was made.
struct RunSetting {
  std::string key;  ///< the scene key it stands for: "hpa.samples", "placement.margin"
  /// The value used, in SI units (a length in m); text for a file name (hpa.file).
  std::variant<double, std::int64_t, std::string> value;
  bool is_length = false;          ///< the value is a length in m
  bool from_command_line = false;  ///< set by `flag`; else the scene's value or its default
  std::string flag;                ///< the flag that sets it ("--samples"), empty if none
};

/// The settings of a run, in the order they are written.
using RunSettings = std::vector<RunSetting>;

}  // namespace workcell::io
