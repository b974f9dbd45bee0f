#include "json_writer.h"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace workcell::io {

std::string JsonEscape(std::string_view text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out;
}

void JsonWriter::NewLine() {
  if (indent_ == 0 || (!inline_.empty() && inline_.back())) return;
  out_ += '\n';
  out_.append(static_cast<std::size_t>(depth_ * indent_), ' ');
}

void JsonWriter::BeforeValue() {
  if (after_key_) {
    after_key_ = false;
    return;
  }
  if (depth_ > 0) {
    if (!first_in_container_) out_ += (!inline_.empty() && inline_.back()) ? ", " : ",";
    NewLine();
  }
  first_in_container_ = false;
}

JsonWriter& JsonWriter::BeginObject() {
  BeforeValue();
  out_ += '{';
  ++depth_;
  inline_.push_back(false);
  first_in_container_ = true;
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  --depth_;
  const bool empty = first_in_container_;
  inline_.pop_back();
  if (!empty) NewLine();
  out_ += '}';
  first_in_container_ = false;
  if (depth_ == 0 && indent_ > 0) out_ += '\n';
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  BeforeValue();
  out_ += '[';
  ++depth_;
  inline_.push_back(false);
  first_in_container_ = true;
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  --depth_;
  const bool empty = first_in_container_;
  inline_.pop_back();
  if (!empty) NewLine();
  out_ += ']';
  first_in_container_ = false;
  return *this;
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  BeforeValue();
  out_ += '"';
  out_ += JsonEscape(key);
  out_ += "\": ";
  after_key_ = true;
  return *this;
}

JsonWriter& JsonWriter::String(std::string_view value) {
  BeforeValue();
  out_ += '"';
  out_ += JsonEscape(value);
  out_ += '"';
  return *this;
}

JsonWriter& JsonWriter::Number(double value) {
  BeforeValue();
  out_ += FormatShortest(value);
  return *this;
}

JsonWriter& JsonWriter::Fixed(double value, int decimals) {
  BeforeValue();
  out_ += FormatFixed(value, decimals);
  return *this;
}

JsonWriter& JsonWriter::Integer(long long value) {
  BeforeValue();
  out_ += std::to_string(value);
  return *this;
}

JsonWriter& JsonWriter::Bool(bool value) {
  BeforeValue();
  out_ += value ? "true" : "false";
  return *this;
}

JsonWriter& JsonWriter::NumberRow(const std::vector<double>& values, int decimals) {
  BeforeValue();
  out_ += '[';
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) out_ += ", ";
    out_ += decimals < 0 ? FormatShortest(values[k]) : FormatFixed(values[k], decimals);
  }
  out_ += ']';
  return *this;
}

}  // namespace workcell::io
