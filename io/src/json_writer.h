#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "workcell/common/number_format.h"

namespace workcell::io {

/// A small streaming JSON writer with deterministic number formatting (shortest round-trip
/// representation, or a fixed number of decimals), so that the same values give the same bytes.
class JsonWriter {
 public:
  /// `indent` spaces per level; 0 writes one line.
  explicit JsonWriter(int indent = 2) : indent_(indent) {}

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  /// Key of the next value inside an object.
  JsonWriter& Key(std::string_view key);
  JsonWriter& String(std::string_view value);
  /// Shortest representation that reads back to the same double; non-finite values as null.
  JsonWriter& Number(double value);
  /// Rounded to `decimals` places, trailing zeros dropped.
  JsonWriter& Fixed(double value, int decimals);
  JsonWriter& Integer(long long value);
  JsonWriter& Bool(bool value);
  /// A short array of numbers on one line: [a, b, c].
  JsonWriter& NumberRow(const std::vector<double>& values, int decimals = -1);

  const std::string& str() const { return out_; }

 private:
  void BeforeValue();
  void NewLine();

  std::string out_;
  int indent_;
  int depth_ = 0;
  bool first_in_container_ = true;
  bool after_key_ = false;
  std::vector<bool> inline_;  // containers written on one line
};

/// `text` with JSON string escapes, without the quotes.
std::string JsonEscape(std::string_view text);

}  // namespace workcell::io
