#pragma once

#include <stdexcept>
#include <string>

namespace workcell {

/// Thrown for bad input a user can fix: a file, a key, a flag or a value. The message names the
/// file (or option), the key or line, what was expected and what was found. `workcell` prints it
/// and exits with code 2. Numerical outcomes (an empty HPA, an infeasible placement) are never
/// reported this way; they are results with a status. Library messages name options and keys
/// (`samples`, `hpa.cell`), never command-line flags: the commands add their own prefix.
class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace workcell
