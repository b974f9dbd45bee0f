#pragma once

// What every harness in fuzz/ shares: the bytes libFuzzer gives, written to a file with the
// extension the reader dispatches on, in one scratch folder per process (made on first use,
// reused for every input, removed at exit); and the rule that an InputError is an expected
// outcome while anything else (another exception, a broken postcondition, a sanitizer report)
// is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "workcell/common/input_error.h"
#include "workcell/placement/polyline.h"
#include "workcell/robot/robot_model.h"

namespace workcell::fuzz {

/// This process's scratch folder, /tmp/workcell-fuzz-XXXXXX (TMPDIR honoured).
const std::string& ScratchDir();

/// Writes `size` bytes at `data` to `name` (a path relative to ScratchDir(), folders made as
/// needed) and returns the file's path.
std::string WriteInput(const std::uint8_t* data, std::size_t size, const std::string& name);

/// Prints "fuzz: postcondition failed: WHAT" and aborts, so that libFuzzer keeps the input as a
/// crash: a reader returned something its header says it never returns.
[[noreturn]] void Broken(const std::string& what);

/// The contract of LoadPaths (path_file.h): at least one polyline, each with at least 2 points,
/// every coordinate finite.
void RequireUsablePaths(const std::vector<placement::Polyline>& polylines);

/// What every model reader returns: at least one joint; every pose, axis, offset and limit
/// finite; unit axes; q_min <= q_max; capsule radii > 0.
void RequireUsableModel(const robot::RobotModel& model);

/// Runs `read` on one input: returns normally when it returns or throws InputError. Any other
/// exception (std::logic_error from WORKCELL_CHECK included) leaves the harness, and libFuzzer
/// reports the uncaught exception as a crash.
template <class Read>
void ExpectOnlyInputErrors(Read&& read) {
  try {
    read();
  } catch (const InputError&) {
    // Bad input, reported as the reader promises.
  }
}

}  // namespace workcell::fuzz
