#pragma once

// The one JSON serializer of workcell::io (private: public headers never see nlohmann). Writers
// build a nlohmann::ordered_json document (keys stay in insertion order) and write it here, with
// the layout and number formatting that make equal values give equal bytes.
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace workcell::io {

using OrderedJson = nlohmann::ordered_json;

/// How a document's floating-point numbers are written. A float whose nearest enclosing key is
/// listed is rounded to that key's decimals (FormatFixed: "0.25", "-3", "0" for a value that
/// rounds to zero); every other float is written in the shortest form that reads back to the
/// same double (FormatShortest: "0.5", "1e-07", "0" for -0). Non-finite floats are written as
/// null (JSON has no infinity or NaN); integers (int, std::int64_t, std::uint64_t values) as
/// integers, whatever their key.
///
/// Example: {{"rough", 6}} writes the points of "rough": [[0.1234567, 1.0]] as [0.123457, 1].
/// One table per file format, so the decimals of every key are stated in one place.
class JsonNumbers {
 public:
  JsonNumbers() = default;
  /// `fixed`: (key, decimals >= 0) pairs.
  JsonNumbers(std::initializer_list<std::pair<std::string_view, int>> fixed);

  /// Decimals of floats under `key`; -1 for the shortest form.
  int Decimals(std::string_view key) const;

 private:
  std::vector<std::pair<std::string, int>> fixed_;
};

/// `document` as text: objects and arrays one member per line, indented two spaces a level,
/// `"key": value`; a non-empty array holding only numbers on one line, `[r, z]`; empty
/// containers as `{}` and `[]`; a newline at the end. Numbers as `numbers` says, strings as
/// JsonString writes them. Precondition (WORKCELL_CHECK): no binary or discarded values.
std::string WriteJson(const OrderedJson& document, const JsonNumbers& numbers = {});

/// `text` with each ill-formed UTF-8 sequence (a Latin-1 byte, a truncated or overlong
/// sequence, an encoded surrogate, a code point above U+10FFFF) replaced by U+FFFD, one per
/// maximal ill-formed subpart as the Unicode standard recommends; well-formed text unchanged.
std::string ValidUtf8(std::string_view text);

/// `text` as a JSON string literal, quotes included, always valid UTF-8 (ValidUtf8): `"` and
/// `\` escaped, \n and \t as such, every other control character (< 0x20) as \u00XX, every
/// other character as it is.
std::string JsonString(std::string_view text);

}  // namespace workcell::io
