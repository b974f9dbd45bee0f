#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace workcell::cli {

/// One option of a subcommand.
struct OptionSpec {
  std::string name;      ///< without the leading "--"
  std::string metavar;   ///< empty for a flag that takes no value
  std::string help;
};

/// Command-line arguments of one subcommand: positionals and --options (`--x v` or `--x=v`).
class Arguments {
 public:
  /// @throws InputError for an unknown option or a missing value, naming the option.
  Arguments(const std::string& command, const std::vector<OptionSpec>& specs,
            const std::vector<std::string>& args);

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  /// The option's value; the last one when it was given several times.
  std::optional<std::string> get(const std::string& name) const;
  /// Every value of a repeatable option, in command-line order (empty when not given).
  std::vector<std::string> get_all(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// The one positional argument, `what` naming it ("MODEL", "SCENE").
  /// @throws InputError when there are none or several.
  const std::string& OnlyPositional(const std::string& what) const;

  /// Option parsers: @throws InputError naming the option, what was expected and what was found.
  double GetDouble(const std::string& name, double fallback) const;
  std::int64_t GetInt(const std::string& name, std::int64_t fallback, std::int64_t min) const;
  std::vector<double> GetDoubleList(const std::string& name,
                                    const std::vector<double>& fallback) const;

 private:
  std::string command_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::vector<std::string>> all_values_;
  std::vector<std::string> positionals_;
};

/// Usage text: "usage: workcell COMMAND ...", a description, then one line per option.
std::string Usage(const std::string& synopsis, const std::string& description,
                  const std::vector<OptionSpec>& specs);

/// Parses a decimal number, whole string, finite; std::nullopt otherwise.
std::optional<double> ParseDouble(const std::string& text);

/// True when any argument is -h or --help.
bool WantsHelp(const std::vector<std::string>& args);

}  // namespace workcell::cli
