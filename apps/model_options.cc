#include "model_options.h"

#include <string>

#include "workcell/common/input_error.h"

namespace workcell::cli {

const std::vector<OptionSpec>& ModelOptionSpecs() {
  // Help lines fit 100 columns after Usage's 26-column option names.
  static const std::vector<OptionSpec> kSpecs = {
      {"base", "LINK", "URDF: the link whose frame is B (default: the root link)"},
      {"tip", "LINK", "URDF: the flange link F (default: the leaf after most revolute joints)"},
      {"package-path", "DIR",
       "URDF: package:// search folders, after the URDF's own (repeatable, A:B)"},
  };
  return kSpecs;
}

std::vector<OptionSpec> WithModelOptions(std::vector<OptionSpec> specs) {
  for (const OptionSpec& spec : ModelOptionSpecs()) specs.push_back(spec);
  return specs;
}

io::ModelLoadOptions ModelLoadOptionsFrom(const Arguments& arguments, const std::string& command) {
  auto non_empty = [&](const std::string& name, const std::string& value) {
    if (value.empty()) {
      throw InputError("workcell " + command + ": --" + name + ": expected " +
                       (name == "package-path" ? "a folder" : "a link name") + ", found ''");
    }
    return value;
  };
  io::ModelLoadOptions options;
  if (const auto base = arguments.get("base")) options.base_link = non_empty("base", *base);
  if (const auto tip = arguments.get("tip")) options.tip_link = non_empty("tip", *tip);
  for (const std::string& value : arguments.get_all("package-path")) {
    const std::size_t before = options.package_paths.size();
    std::size_t start = 0;
    while (true) {
      const std::size_t colon = value.find(':', start);
      const std::string dir =
          value.substr(start, colon == std::string::npos ? colon : colon - start);
      if (!dir.empty()) options.package_paths.push_back(dir);
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
    if (options.package_paths.size() == before) non_empty("package-path", "");
  }
  return options;
}

}  // namespace workcell::cli
