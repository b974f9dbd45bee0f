#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

#include "direction.h"
#include "path_formats.h"
#include "workcell/common/input_error.h"

namespace workcell::io::internal {
namespace {

constexpr std::array<const char*, 6> kFieldNames = {"x", "y", "z", "ax", "ay", "az"};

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
  std::size_t columns = 0;  // of the first data row
  int columns_line = 0;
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
    // x,y,z or x,y,z,ax,ay,az (a per-point tool axis, unit-free); every row alike.
    if (fields.size() != 3 && fields.size() != 6) {
      throw InputError(place + "expected three numbers x,y,z or six x,y,z,ax,ay,az, found " +
                       std::to_string(fields.size()) + (fields.size() == 1 ? " field" : " fields") +
                       " in " + Quote(row));
    }
    if (columns == 0) {
      columns = fields.size();
      columns_line = line_number;
    } else if (fields.size() != columns) {
      throw InputError(place + "expected " + std::to_string(columns) + " numbers as on line " +
                       std::to_string(columns_line) + ", found " + std::to_string(fields.size()) +
                       " in " + Quote(row));
    }
    std::array<double, 6> v{};
    for (std::size_t i = 0; i < fields.size(); ++i) {
      switch (ParseDouble(fields[i], &v[i])) {
        case NumberStatus::kOk:
          break;
        case NumberStatus::kNotANumber:
          throw InputError(place + "expected a number for " + kFieldNames[i] + ", found " +
                           Quote(fields[i]) + " in " + Quote(row));
        case NumberStatus::kNotFinite:
          throw InputError(place + "expected a finite number for " + kFieldNames[i] + ", found " +
                           Quote(fields[i]) + " in " + Quote(row));
      }
    }
    const Eigen::Vector3d p(v[0], v[1], v[2]);
    if (columns == 6) {
      const std::optional<Eigen::Vector3d> axis = UnitDirection(Eigen::Vector3d(v[3], v[4], v[5]));
      if (!axis) {
        throw InputError(place + "expected a non-zero tool axis ax,ay,az, found " + Quote(row));
      }
      polyline.axes_P.push_back(*axis);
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
    if (!polyline.axes_P.empty()) polyline.axes_P.resize(polyline.points_P.size());
  }
  return {std::move(polyline)};
}

}  // namespace workcell::io::internal
