#pragma once

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace workcell {

/// Shortest decimal text that reads back to the same double ("0.5", "1e-07", "60"), as numbers
/// are written in outputs and messages; "0" for either zero; "null" for a non-finite value
/// (JSON has no infinity). Every finite double fits the buffer (at most 24 characters), and a
/// failure of std::to_chars could only be a bug, so it throws std::logic_error instead of
/// writing whatever the buffer held.
inline std::string FormatShortest(double value) {
  if (!std::isfinite(value)) return "null";
  if (value == 0.0) return "0";  // no "-0"
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  if (result.ec != std::errc()) throw std::logic_error("FormatShortest: to_chars failed");
  return std::string(buffer, result.ptr);
}

/// `value` rounded to `decimals` places, trailing zeros and a trailing point dropped ("0.25",
/// "-3"); "0" for a value that rounds to zero; "null" for a non-finite value. From 1e16 on, where
/// a double has no digits after the point to round, the shortest form ("1e+58"): never a
/// truncated or overflowing text.
inline std::string FormatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return "null";
  if (std::abs(value) >= 1e16) return FormatShortest(value);
  char buffer[128];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, decimals);
  if (result.ec != std::errc()) return FormatShortest(value);
  std::string s(buffer, result.ptr);
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0') s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  if (s == "-0") s = "0";
  return s;
}

/// A number for a message, as a person would write it: the shortest text that reads back to the
/// same double, in plain notation for 1e-5 <= |value| < 1e16 ("400000", "0.001", "60") and in
/// the shortest form otherwise ("1e+300"); "inf", "-inf" and "nan" for non-finite values.
inline std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  const double magnitude = std::abs(value);
  if (value == 0.0 || magnitude < 1e-5 || magnitude >= 1e16) return FormatShortest(value);
  char buffer[64];
  const auto result =
      std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  if (result.ec != std::errc()) return FormatShortest(value);
  return std::string(buffer, result.ptr);
}

}  // namespace workcell
