#include "path_file.h"

#include <assimp/Importer.hpp>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "file_util.h"
#include "path_formats.h"
#include "workcell/common/input_error.h"
#include "workcell/common/precondition.h"

namespace workcell::io {
namespace internal {

std::string Quote(std::string_view text) {
  constexpr std::size_t kMax = 60;
  std::string out = "'";
  for (std::size_t i = 0; i < text.size() && i < kMax; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > kMax) out += "...";
  return out + "'";
}

std::string_view Trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

NumberStatus ParseDouble(std::string_view text, double* value) {
  // from_chars rejects a leading '+', which spreadsheets and CAD exports do write.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-' && text[1] != '+') {
    text.remove_prefix(1);
  }
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  if (ec == std::errc::result_out_of_range && ptr == end) return NumberStatus::kNotFinite;
  if (ec != std::errc() || ptr != end) return NumberStatus::kNotANumber;
  return std::isfinite(*value) ? NumberStatus::kOk : NumberStatus::kNotFinite;
}

bool ParseInt(std::string_view text) {
  if (text.size() > 1 && text.front() == '+') text.remove_prefix(1);
  long long value = 0;
  const char* const end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  return ec == std::errc() && ptr == end;
}

void DropRepeatedStart(placement::Polyline* polyline) {
  std::vector<Eigen::Vector3d>& p = polyline->points_P;
  if (polyline->closed && p.size() > 2 && p.back() == p.front()) p.pop_back();
}

}  // namespace internal

using internal::AssimpFormats;
using internal::CheckReadableFile;
using internal::LoadAssimpPaths;
using internal::LoadCsvPaths;
using internal::LoadDxfPaths;
using internal::LowerExtension;
using internal::Quote;

std::vector<placement::Polyline> LoadPaths(const std::string& path, double length_scale) {
  WORKCELL_CHECK(length_scale > 0.0 && std::isfinite(length_scale));
  const std::string ext = LowerExtension(path);
  if (ext == ".csv" || ext == ".dxf") {
    CheckReadableFile(path, "path file");
    return ext == ".csv" ? LoadCsvPaths(path, length_scale) : LoadDxfPaths(path, length_scale);
  }
  // The extension is checked before the file, so that a typo in it is reported as such.
  Assimp::Importer importer;
  if (ext.empty() || !importer.IsExtensionSupported(ext.c_str())) {
    throw InputError(path + ": expected a path file .csv, .dxf or a mesh format assimp reads (" +
                     AssimpFormats(importer) + "), found " +
                     (ext.empty() ? std::string("no extension") : "extension " + Quote(ext)));
  }
  CheckReadableFile(path, "path file");
  return LoadAssimpPaths(importer, path, length_scale);
}

}  // namespace workcell::io
