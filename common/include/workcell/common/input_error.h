#pragma once

#include <stdexcept>
#include <string>
#include <utility>

namespace workcell {

/// Thrown for bad input a user can fix: a file, a key, a flag or a value. The message names the
/// file (or option), the key or line, what was expected and what was found. `workcell` prints it
/// and exits with code 2. Numerical outcomes (an empty HPA, an infeasible placement) are never
/// reported this way; they are results with a status. Library messages name options and keys
/// (`samples`, `hpa.cell`), never command-line flags: the commands add their own prefix.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  /// Bad input of the setting `key` (an option's or a key's name: "samples", "map_cell"): the
  /// message is "KEY: DETAIL", and key() says which setting, so that a front end can name it
  /// its own way (a command-line flag, a scene key) without reading the message.
  InputError(std::string key, const std::string& detail)
      : std::runtime_error(key + ": " + detail), key_(std::move(key)), detail_(detail) {}

  /// Bad input at `line` (from 1; 0 when not known) of `file`, of the key `key` (may be empty):
  /// the message is "FILE:LINE: KEY: DETAIL" (without the parts not known).
  InputError(std::string file, int line, std::string key, const std::string& detail)
      : std::runtime_error(Located(file, line, key, detail)),
        key_(std::move(key)),
        detail_(detail),
        file_(std::move(file)),
        line_(line) {}

  /// The setting the error is about; empty when the message alone names it.
  const std::string& key() const { return key_; }
  /// What is wrong with the setting: the message after "KEY: " (empty without a key or file).
  const std::string& detail() const { return detail_; }
  /// The file the bad input is in, and its line (from 1): empty and 0 when not given.
  const std::string& file() const { return file_; }
  int line() const { return line_; }

 private:
  static std::string Located(const std::string& file, int line, const std::string& key,
                             const std::string& detail) {
    // Appended piece by piece: GCC 12 warns of a false overlap in chained + (-Wrestrict, bug
    // 105651).
    std::string message = file;
    if (line > 0) message.append(":").append(std::to_string(line));
    message.append(": ");
    if (!key.empty()) message.append(key).append(": ");
    return message.append(detail);
  }

  std::string key_, detail_, file_;
  int line_ = 0;
};

}  // namespace workcell
