#pragma once

#include <stdexcept>
#include <string>

/// WORKCELL_CHECK(condition): the libraries' one way to state a precondition that only a
/// programming error can break (a caller passing a joint vector of the wrong size, say). It is
/// always on and throws std::logic_error naming the condition, the file and the line; `workcell`
/// reports it as an internal error (exit 3). Bad input is never checked this way: that is an
/// InputError (input_error.h) with a message the user can act on.
#define WORKCELL_CHECK(condition)                                                        \
  do {                                                                                   \
    if (!(condition)) ::workcell::internal::CheckFailed(#condition, __FILE__, __LINE__); \
  } while (false)

namespace workcell::internal {

[[noreturn]] inline void CheckFailed(const char* condition, const char* file, int line) {
  throw std::logic_error(std::string(file) + ":" + std::to_string(line) +
                         ": precondition failed: " + condition);
}

}  // namespace workcell::internal
