#pragma once

#include <vector>

#include "cli.h"
#include "workcell/io/model_file.h"

namespace workcell::cli {

/// The options of every command that loads a robot model: --base LINK, --tip LINK and
/// --package-path DIR (repeatable, or colon-separated). They apply to URDF models only.
const std::vector<OptionSpec>& ModelOptionSpecs();

/// `specs` followed by ModelOptionSpecs().
std::vector<OptionSpec> WithModelOptions(std::vector<OptionSpec> specs);

/// The model-loading options given on the command line: base and tip link names, and the
/// package paths in command-line order (colon-separated lists split).
/// @throws InputError for an empty --base, --tip or --package-path value, naming the option.
io::ModelLoadOptions ModelLoadOptionsFrom(const Arguments& arguments, const std::string& command);

}  // namespace workcell::cli
