#include "path_formats.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "workcell/common/input_error.h"

namespace workcell::io::internal {
namespace {

constexpr std::array<const char*, 3> kAxisNames = {"x", "y", "z"};

std::vector<std::string_view> SplitFields(std::string_view row) {
  std::vector<std::string_view> fields;
  for (;;) {
    const std::size_t comma = row.find(',');
    fields.push_back(Trim(row.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    row.remove_prefix(comma + 1);
  }
}

/// True when `field` begins like a number, "1;2;3" and "2.5mm" included.
bool StartsNumeric(std::string_view field) {
  if (field.size() > 1 && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const std::from_chars_result result =
      std::from_chars(field.data(), field.data() + field.size(), value);
  return result.ptr != field.data();
}

/// A header row is the first non-blank row when none of its fields begins like a number, so
/// that a malformed first data row such as "1,2" or "1;2;3" is reported rather than skipped.
bool LooksLikeHeader(const std::vector<std::string_view>& fields) {
  return std::none_of(fields.begin(), fields.end(), StartsNumeric);
}

}  // namespace

std::vector<placement::Polyline> LoadCsvPaths(const std::string& path, double length_scale) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open path file for reading");
  placement::Polyline polyline;
  polyline.name = path;
  std::string line;
  int line_number = 0;
  bool seen_row = false;
  while (std::getline(in, line)) {
    ++line_number;
    std::string_view row = line;
    // A UTF-8 byte order mark, as spreadsheet programs write it.
    if (line_number == 1 && row.substr(0, 3) == "\xEF\xBB\xBF") row.remove_prefix(3);
    row = Trim(row);
    if (row.empty()) continue;
    const std::vector<std::string_view> fields = SplitFields(row);
    const bool first_row = !seen_row;
    seen_row = true;
    if (first_row && LooksLikeHeader(fields)) continue;
    const std::string place = path + ": line " + std::to_string(line_number) + ": ";
    if (fields.size() != 3) {
      throw InputError(place + "expected three numbers x,y,z, found " +
                       std::to_string(fields.size()) + (fields.size() == 1 ? " field" : " fields") +
                       " in " + Quote(row));
    }
    Eigen::Vector3d p;
    for (int i = 0; i < 3; ++i) {
      switch (ParseDouble(fields[i], &p[i])) {
        case NumberStatus::kOk:
          break;
        case NumberStatus::kNotANumber:
          throw InputError(place + "expected a number for " + kAxisNames[i] + ", found " +
                           Quote(fields[i]) + " in " + Quote(row));
        case NumberStatus::kNotFinite:
          throw InputError(place + "expected a finite number for " + kAxisNames[i] + ", found " +
                           Quote(fields[i]) + " in " + Quote(row));
      }
    }
    polyline.points_P.push_back(p * length_scale);
  }
  if (in.bad()) throw InputError(path + ": read error after line " + std::to_string(line_number));
  if (polyline.points_P.size() < 2) {
    throw InputError(path + ": expected at least 2 points (x,y,z rows), found " +
                     std::to_string(polyline.points_P.size()));
  }
  // A CSV has no closed flag: a last row repeating the first is how a loop is written.
  if (polyline.points_P.size() > 3 && polyline.points_P.back() == polyline.points_P.front()) {
    polyline.closed = true;
    DropRepeatedStart(&polyline);
  }
  return {std::move(polyline)};
}

}  // namespace workcell::io::internal
