#pragma once

// Little-endian fields of io's binary files (hpa_map.bin, hpa_cmap.bin): the same bytes on
// every host.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

namespace workcell::io::internal {

/// Appends the low `bytes` bytes of v, least significant first.
inline void PutLittleEndian(std::string* out, std::uint64_t v, int bytes) {
  for (int k = 0; k < bytes; ++k) out->push_back(static_cast<char>((v >> (8 * k)) & 0xff));
}
inline void PutU32(std::string* out, std::uint32_t v) { PutLittleEndian(out, v, 4); }
inline void PutU64(std::string* out, std::uint64_t v) { PutLittleEndian(out, v, 8); }
inline void PutDouble(std::string* out, double x) { PutU64(out, std::bit_cast<std::uint64_t>(x)); }

/// The `bytes` bytes of `in` at `at`, least significant first (the caller checks the size).
inline std::uint64_t GetLittleEndian(std::string_view in, std::size_t at, int bytes) {
  std::uint64_t v = 0;
  for (int k = 0; k < bytes; ++k) {
    v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + k])) << (8 * k);
  }
  return v;
}

}  // namespace workcell::io::internal
