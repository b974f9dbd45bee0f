// libFuzzer harness of the capability map reader: io::ParseCapabilityMap on the bytes of an
// hpa_cmap.bin. An InputError is the expected outcome of bad bytes; a map read back that does
// not write back to the same bytes, or whose lattice disagrees with its header, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "workcell/io/capability_map_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fuzz = workcell::fuzz;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  fuzz::ExpectOnlyInputErrors([&] {
    const workcell::io::CapabilityMapFile file = workcell::io::ParseCapabilityMap(bytes, "hpa_cmap.bin");
    if (file.map.half_rows() != file.header.half_rows ||
        file.map.bins().per_side() != file.header.bins_per_side) {
      fuzz::Broken("hpa_cmap.bin: the map's lattice is not its header's");
    }
    if (workcell::io::CapabilityMapBytes(file.header, file.map) != bytes) {
      fuzz::Broken("hpa_cmap.bin: read back, the map does not write the same bytes");
    }
  });
  return 0;
}
