// libFuzzer harness of the YAML robot model reader: io::LoadRobotModel on a .yaml file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "workcell/io/model_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = workcell::fuzz;
  const std::string path = fuzz::WriteInput(data, size, "model.yaml");
  fuzz::ExpectOnlyInputErrors(
      [&] { fuzz::RequireUsableModel(workcell::io::LoadRobotModel(path)); });
  return 0;
}
