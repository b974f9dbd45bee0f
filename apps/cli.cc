#include "cli.h"

#include <charconv>
#include <cmath>

#include "workcell/common/input_error.h"

namespace workcell::cli {

Arguments::Arguments(const std::string& command, const std::vector<OptionSpec>& specs,
                     const std::vector<std::string>& args)
    : command_(command) {
  for (std::size_t k = 0; k < args.size(); ++k) {
    const std::string& arg = args[k];
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      positionals_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inline_value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inline_value = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    const OptionSpec* spec = nullptr;
    for (const OptionSpec& s : specs) {
      if (s.name == name) spec = &s;
    }
    if (spec == nullptr) {
      throw InputError("workcell " + command_ + ": unknown option --" + name +
                       " (see workcell " + command_ + " --help)");
    }
    if (spec->metavar.empty()) {
      if (inline_value) {
        throw InputError("workcell " + command_ + ": --" + name + " takes no value, found '" +
                         *inline_value + "'");
      }
      values_[name] = "";
      continue;
    }
    if (!inline_value) {
      if (k + 1 >= args.size()) {
        throw InputError("workcell " + command_ + ": --" + name + ": expected " + spec->metavar +
                         ", found nothing");
      }
      inline_value = args[++k];
    }
    values_[name] = *inline_value;
    all_values_[name].push_back(*inline_value);
  }
}

const std::string& Arguments::OnlyPositional(const std::string& what) const {
  if (positionals_.size() != 1) {
    throw InputError("workcell " + command_ + ": expected one " + what + " file, found " +
                     std::to_string(positionals_.size()) + " arguments (see workcell " + command_ +
                     " --help)");
  }
  return positionals_.front();
}

std::optional<std::string> Arguments::get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::string> Arguments::get_all(const std::string& name) const {
  const auto it = all_values_.find(name);
  return it == all_values_.end() ? std::vector<std::string>{} : it->second;
}

std::optional<double> ParseDouble(const std::string& text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || text.empty() || !std::isfinite(value)) return std::nullopt;
  return value;
}

double Arguments::GetDouble(const std::string& name, double fallback) const {
  const auto text = get(name);
  if (!text) return fallback;
  const auto value = ParseDouble(*text);
  if (!value) {
    throw InputError("workcell " + command_ + ": --" + name + ": expected a number, found '" +
                     *text + "'");
  }
  return *value;
}

std::int64_t Arguments::GetInt(const std::string& name, std::int64_t fallback,
                               std::int64_t min) const {
  const auto text = get(name);
  if (!text) return fallback;
  std::int64_t value = 0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, value);
  if (ec != std::errc() || ptr != end || text->empty()) {
    throw InputError("workcell " + command_ + ": --" + name + ": expected a whole number, found '" +
                     *text + "'");
  }
  if (value < min) {
    throw InputError("workcell " + command_ + ": --" + name + ": expected a value >= " +
                     std::to_string(min) + ", found " + *text);
  }
  return value;
}

std::vector<double> Arguments::GetDoubleList(const std::string& name,
                                             const std::vector<double>& fallback) const {
  const auto text = get(name);
  if (!text) return fallback;
  std::vector<double> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = text->find(',', start);
    const std::string item = text->substr(start, comma == std::string::npos ? comma : comma - start);
    const auto value = ParseDouble(item);
    if (!value) {
      throw InputError("workcell " + command_ + ": --" + name +
                       ": expected comma-separated numbers, found '" + item + "' in '" + *text +
                       "'");
    }
    values.push_back(*value);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return values;
}

std::string Usage(const std::string& synopsis, const std::string& description,
                  const std::vector<OptionSpec>& specs) {
  std::string out = "usage: " + synopsis + "\n\n" + description + "\n\noptions:\n";
  for (const OptionSpec& s : specs) {
    std::string left = "  --" + s.name + (s.metavar.empty() ? "" : " " + s.metavar);
    if (left.size() < 26) left.resize(26, ' ');
    else left += "  ";
    out += left + s.help + "\n";
  }
  out += "  -h, --help                show this help\n";
  return out;
}

bool WantsHelp(const std::vector<std::string>& args) {
  for (const std::string& a : args) {
    if (a == "-h" || a == "--help") return true;
  }
  return false;
}

}  // namespace workcell::cli
