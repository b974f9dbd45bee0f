#include "capability_map_file.h"

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "file_util.h"
#include "little_endian.h"
#include "performance_map.h"
#include "workcell/common/input_error.h"
#include "workcell/common/number_format.h"
#include "workcell/robot/performance_index.h"

namespace workcell::io {
namespace {

constexpr std::string_view kMagic = "WCCMAP01";
constexpr std::uint32_t kMaxText = 4096;
constexpr std::uint32_t kMaxJoints = 8;
constexpr double kHeaderTol = 1e-9;

using internal::PutDouble;
using internal::PutU32;
using internal::PutU64;

void PutText(std::string* out, const std::string& text) {
  PutU32(out, static_cast<std::uint32_t>(text.size()));
  out->append(text);
}

// Reads the fields in order; any read past the end is a truncated file.
class Reader {
 public:
  Reader(const std::string& bytes, const std::string& path) : bytes_(bytes), path_(path) {}

  [[noreturn]] void Fail(const std::string& what) const {
    throw InputError(path_ + ": " + what + " (compute the map again: workcell hpa MODEL --map)");
  }
  void Need(std::size_t n, const char* field) const {
    if (bytes_.size() - at_ < n) {
      Fail(std::string("truncated: the file ends in ") + field + " at byte " +
           std::to_string(bytes_.size()) + " (expected " + std::to_string(n) + " more bytes)");
    }
  }
  std::uint64_t U(int n, const char* field) {
    Need(static_cast<std::size_t>(n), field);
    const std::uint64_t v = internal::GetLittleEndian(bytes_, at_, n);
    at_ += static_cast<std::size_t>(n);
    return v;
  }
  double Double(const char* field) {
    const double v = std::bit_cast<double>(U(8, field));
    if (!std::isfinite(v))
      Fail(std::string(field) + ": expected a finite number, found " + FormatNumber(v));
    return v;
  }
  std::string Text(const char* field) {
    const std::uint64_t n = U(4, field);
    if (n > kMaxText) {
      Fail(std::string(field) + ": expected at most " + std::to_string(kMaxText) +
           " bytes, found a length of " + std::to_string(n));
    }
    Need(n, field);
    std::string text = bytes_.substr(at_, n);
    at_ += n;
    return text;
  }
  std::size_t at() const { return at_; }
  void Skip(std::size_t n) { at_ += n; }

 private:
  const std::string& bytes_;
  const std::string& path_;
  std::size_t at_ = 0;
};

// "[a, b, ...]". Appended, not "[" + ...: GCC 12 warns of a false overlap there (-Wrestrict,
// bug 105651).
template <class V>
std::string List(const V& v, double scale = 1.0) {
  std::string text(1, '[');
  for (int k = 0; k < static_cast<int>(v.size()); ++k) {
    if (k > 0) text += ", ";
    text += FormatNumber(v[k] * scale);
  }
  return text += ']';
}

std::string Vector(const Eigen::Vector3d& v) { return List(v); }

}  // namespace

CapabilityMapHeader HeaderOf(const hpa::HpaResult& result) {
  CapabilityMapHeader h;
  h.robot = result.robot;
  h.chain_hash = result.chain.hash;
  h.X_FT = result.chain.X_FT;
  h.limits = result.chain.limits;
  h.index = std::string(robot::ToString(result.options.index));
  if (result.capability.has_value()) {
    h.cell = result.capability->cell();
    h.half_rows = result.capability->half_rows();
    h.bins_per_side = result.capability->bins().per_side();
  }
  h.samples = result.options.samples;
  h.seed = result.options.seed;
  return h;
}

std::vector<std::string> HeaderDifferences(const CapabilityMapHeader& file,
                                           const CapabilityMapHeader& expected) {
  std::vector<std::string> out;
  auto differ = [&](const std::string& what, const std::string& in_file,
                    const std::string& wanted) {
    out.push_back(what + ": " + in_file + " in the map, " + wanted + " expected");
  };
  if (file.chain_hash != expected.chain_hash) {
    differ("chain (joint axes and TCP at q = 0)", file.chain_hash + " ('" + file.robot + "')",
           expected.chain_hash + " ('" + expected.robot + "')");
  }
  if ((file.X_FT.translation() - expected.X_FT.translation()).norm() > kHeaderTol) {
    differ("TCP (X_FT) translation (m)", Vector(file.X_FT.translation()),
           Vector(expected.X_FT.translation()));
  }
  if ((file.X_FT.linear() - expected.X_FT.linear()).cwiseAbs().maxCoeff() > kHeaderTol) {
    differ("TCP (X_FT) rotation", "z axis " + Vector(file.X_FT.linear().col(2)),
           "z axis " + Vector(expected.X_FT.linear().col(2)));
  }
  if (file.limits.size() != expected.limits.size()) {
    differ("joints", std::to_string(file.limits.size()), std::to_string(expected.limits.size()));
  } else {
    for (std::size_t k = 0; k < file.limits.size(); ++k) {
      if ((file.limits[k] - expected.limits[k]).cwiseAbs().maxCoeff() > kHeaderTol) {
        const double deg = 180.0 / 3.14159265358979323846;
        differ("joint " + std::to_string(k + 1) + " limits (deg)", List(file.limits[k], deg),
               List(expected.limits[k], deg));
      }
    }
  }
  if (file.index != expected.index) differ("index", file.index, expected.index);
  if (std::abs(file.cell - expected.cell) > kHeaderTol) {
    differ("cell (m)", FormatNumber(file.cell), FormatNumber(expected.cell));
  }
  if (file.bins_per_side != expected.bins_per_side) {
    differ("direction bins a side", std::to_string(file.bins_per_side),
           std::to_string(expected.bins_per_side));
  }
  if (file.samples != expected.samples) {
    differ("samples", std::to_string(file.samples), std::to_string(expected.samples));
  }
  if (file.seed != expected.seed) {
    differ("seed", std::to_string(file.seed), std::to_string(expected.seed));
  }
  return out;
}

std::string CapabilityMapBytes(const CapabilityMapHeader& header, const hpa::CapabilityMap& map) {
  std::string out(kMagic);
  PutText(&out, header.robot.substr(0, kMaxText));
  PutText(&out, header.chain_hash.substr(0, kMaxText));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) PutDouble(&out, header.X_FT.linear()(r, c));
  }
  for (int r = 0; r < 3; ++r) PutDouble(&out, header.X_FT.translation()(r));
  PutU32(&out, static_cast<std::uint32_t>(header.limits.size()));
  for (const Eigen::Vector2d& l : header.limits) {
    PutDouble(&out, l.x());
    PutDouble(&out, l.y());
  }
  PutText(&out, header.index);
  PutDouble(&out, map.cell());
  PutU32(&out, static_cast<std::uint32_t>(map.half_rows()));
  PutU32(&out, static_cast<std::uint32_t>(map.bins().per_side()));
  PutU64(&out, static_cast<std::uint64_t>(header.samples));
  PutU64(&out, header.seed);
  const int n_bins = map.bins().size();
  std::vector<std::size_t> reached;
  for (std::size_t c = 0; c < map.num_cells(); ++c) {
    if (map.reached(c)) reached.push_back(c);
  }
  PutU64(&out, reached.size());
  out.reserve(out.size() + reached.size() * (4 + 2 * static_cast<std::size_t>(n_bins)) + 8);
  for (std::size_t c : reached) {
    PutU32(&out, static_cast<std::uint32_t>(c));
    const hpa::IndexCode* v = map.values(c);
    for (int b = 0; b < n_bins; ++b) internal::PutLittleEndian(&out, v[b], 2);
  }
  // The checksum of everything before it.
  PutU64(&out, Fnv1a64(out));
  return out;
}

CapabilityMapFile ParseCapabilityMap(const std::string& bytes, const std::string& path) {
  Reader in(bytes, path);
  if (bytes.size() < kMagic.size() || bytes.compare(0, kMagic.size(), kMagic) != 0) {
    in.Fail("not a workcell capability map: expected a file starting \"WCCMAP01\"");
  }
  in.Skip(kMagic.size());
  CapabilityMapFile file;
  CapabilityMapHeader& h = file.header;
  h.robot = in.Text("robot");
  h.chain_hash = in.Text("chain_hash");
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R(r, c) = in.Double("X_FT");
  }
  Eigen::Vector3d t;
  for (int r = 0; r < 3; ++r) t(r) = in.Double("X_FT");
  if ((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() > 1e-6) {
    in.Fail("X_FT: expected a rotation, found a matrix that is not orthonormal");
  }
  h.X_FT.linear() = R;
  h.X_FT.translation() = t;
  const std::uint64_t joints = in.U(4, "joint count");
  if (joints < 1 || joints > kMaxJoints) {
    in.Fail("joint count: expected 1 to " + std::to_string(kMaxJoints) + ", found " +
            std::to_string(joints));
  }
  for (std::uint64_t k = 0; k < joints; ++k) {
    const double lo = in.Double("joint limits");
    const double hi = in.Double("joint limits");
    if (!(lo <= hi)) {
      in.Fail("joint " + std::to_string(k + 1) + " limits: expected q_min <= q_max, found [" +
              FormatNumber(lo) + ", " + FormatNumber(hi) + "]");
    }
    h.limits.emplace_back(lo, hi);
  }
  h.index = in.Text("index");
  if (!robot::PerformanceIndexFromString(h.index)) {
    in.Fail("index: expected a performance index name, found '" + h.index + "'");
  }
  h.cell = in.Double("cell");
  const std::uint64_t half_rows = in.U(4, "half_rows");
  const std::uint64_t per_side = in.U(4, "bins_per_side");
  h.samples = static_cast<std::int64_t>(in.U(8, "samples"));
  h.seed = in.U(8, "seed");
  if (!(h.cell > 0.0) || half_rows < 1 || half_rows > 1'000'000) {
    in.Fail("expected a cell > 0 m and 1 to 1000000 rows, found a cell of " + FormatNumber(h.cell) +
            " m and " + std::to_string(half_rows) + " rows");
  }
  if (per_side < static_cast<std::uint64_t>(hpa::DirectionBins::kMinPerSide) ||
      per_side > static_cast<std::uint64_t>(hpa::DirectionBins::kMaxPerSide)) {
    in.Fail("bins_per_side: expected " + std::to_string(hpa::DirectionBins::kMinPerSide) + " to " +
            std::to_string(hpa::DirectionBins::kMaxPerSide) + ", found " +
            std::to_string(per_side));
  }
  if (h.samples < 1) in.Fail("samples: expected at least 1, found " + std::to_string(h.samples));
  h.half_rows = static_cast<int>(half_rows);
  h.bins_per_side = static_cast<int>(per_side);
  const std::uint64_t n = in.U(8, "cell count");
  const std::size_t n_bins = per_side * per_side;
  const std::size_t entry = 4 + 2 * n_bins;
  // The exact size the header and n imply, checked before the lattice is built.
  const std::size_t rest = bytes.size() - in.at();
  if (n > (rest - std::min<std::size_t>(rest, 8)) / entry || rest != n * entry + 8) {
    in.Fail("truncated or padded: expected " + std::to_string(in.at()) + " + " + std::to_string(n) +
            " x " + std::to_string(entry) + " + 8 bytes, found " + std::to_string(bytes.size()));
  }
  const std::uint64_t stored = internal::GetLittleEndian(bytes, bytes.size() - 8, 8);
  const std::string_view body = std::string_view(bytes).substr(0, bytes.size() - 8);
  if (stored != Fnv1a64(body)) {
    in.Fail("checksum: the bytes' FNV-1a 64 is " + Fnv1a64Hex(body) +
            ", not the one the file ends with (a damaged copy)");
  }
  // The dense lattice the header asks for, bounded by what the file holds: a map lists its
  // reached cells, a fraction of the lattice (the MH12's: 42 %), so a header of a few bytes
  // cannot make the reader allocate gigabytes.
  const double lattice_bytes = 2.0 * (half_rows + 1.0) * (2.0 * half_rows) * n_bins * 2.0;
  const double allowed = std::max(8e6, 64.0 * static_cast<double>(bytes.size()));
  if (lattice_bytes > allowed) {
    in.Fail("the header's lattice (" + std::to_string(half_rows) + " rows, " +
            std::to_string(n_bins) + " bins: " + FormatNumber(std::round(lattice_bytes / 1e6)) +
            " MB) is out of proportion to the file's " + std::to_string(n) +
            " listed cells: expected at most 64 times the file's size");
  }
  try {
    file.map = hpa::CapabilityMap::WithHalfRows(h.cell, h.half_rows, h.bins_per_side);
  } catch (const InputError& e) {
    in.Fail(e.what());
  }
  std::uint64_t previous = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    const std::uint64_t c = in.U(4, "cell index");
    if (c >= file.map.num_cells() || (k > 0 && c <= previous)) {
      in.Fail("cell entry " + std::to_string(k + 1) + ": expected an increasing index below " +
              std::to_string(file.map.num_cells()) + ", found " + std::to_string(c));
    }
    hpa::IndexCode* v = file.map.mutable_values(c);
    bool any = false;
    for (std::size_t b = 0; b < n_bins; ++b) {
      v[b] = static_cast<hpa::IndexCode>(in.U(2, "values"));
      any = any || v[b] != 0;
    }
    if (!any) {
      in.Fail("cell entry " + std::to_string(k + 1) + ": listed, but every bin is empty (a " +
              "listed cell holds at least one sample)");
    }
    previous = c;
  }
  return file;
}

CapabilityMapFile ReadCapabilityMap(const std::string& path, const CapabilityMapHeader& expected) {
  if (std::string why; !internal::IsRegularFile(path, &why)) {
    throw InputError(path + ": cannot open the capability map (" + why +
                     "): compute it with workcell hpa MODEL --map");
  }
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (!ec && size > hpa::CapabilityMap::kMaxBytes + 1e6) {
    throw InputError(path + ": the capability map is " + std::to_string(size) +
                     " bytes; expected at most " +
                     FormatNumber((hpa::CapabilityMap::kMaxBytes + 1e6) / 1e6) + " MB");
  }
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in && !in.eof()) throw InputError(path + ": cannot read the capability map");
  CapabilityMapFile file = ParseCapabilityMap(text.str(), path);
  const std::vector<std::string> differences = HeaderDifferences(file.header, expected);
  if (!differences.empty()) {
    // One line, the differences joined: a message a log or a terminal keeps together.
    std::string what;
    for (const std::string& d : differences) what += (what.empty() ? " " : "; ") + d;
    throw InputError(path +
                     ": the capability map was computed for another robot, tool or "
                     "sampling ('" +
                     file.header.robot + "'):" + what +
                     "; compute it again for this one (workcell hpa MODEL --map)");
  }
  return file;
}

}  // namespace workcell::io
