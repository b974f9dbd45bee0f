// libFuzzer harness of the CSV path reader: io::LoadPaths on a .csv file. An InputError is
// the expected outcome of bad bytes; a result without a usable polyline is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "path_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = workcell::fuzz;
  const std::string path = fuzz::WriteInput(data, size, "paths.csv");
  fuzz::ExpectOnlyInputErrors(
      [&] { fuzz::RequireUsablePaths(workcell::io::LoadPaths(path, 1.0)); });
  return 0;
}
