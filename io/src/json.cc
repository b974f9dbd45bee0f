#include "json.h"

#include <cstdint>
#include <string>

#include "workcell/common/number_format.h"
#include "workcell/common/precondition.h"

namespace workcell::io {
namespace {

constexpr int kIndent = 2;
constexpr char kReplacement[] = "\xEF\xBF\xBD";  // U+FFFD in UTF-8

bool InRange(unsigned char c, unsigned char lo, unsigned char hi) { return c >= lo && c <= hi; }

// Length of the well-formed UTF-8 sequence at text[k] (Unicode Table 3-7), or, when it is
// ill-formed, minus the length of its maximal ill-formed subpart (at least 1).
int SequenceLength(std::string_view text, std::size_t k) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(k);
  if (lead < 0x80) return 1;
  int length = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // range of the second byte
  if (InRange(lead, 0xC2, 0xDF)) {
    length = 2;
  } else if (InRange(lead, 0xE0, 0xEF)) {
    length = 3;
    if (lead == 0xE0) lo = 0xA0;  // no overlong forms
    if (lead == 0xED) hi = 0x9F;  // no surrogates
  } else if (InRange(lead, 0xF0, 0xF4)) {
    length = 4;
    if (lead == 0xF0) lo = 0x90;  // no overlong forms
    if (lead == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return -1;  // a continuation byte, C0, C1 or F5..FF: never in UTF-8
  }
  for (int n = 1; n < length; ++n) {
    if (k + n >= text.size()) return -n;
    const unsigned char c = byte(k + n);
    if (n == 1 ? !InRange(c, lo, hi) : !InRange(c, 0x80, 0xBF)) return -n;
  }
  return length;
}

class Writer {
 public:
  Writer(const JsonNumbers& numbers, std::string* out) : numbers_(numbers), out_(*out) {}

  void Value(const OrderedJson& value, int decimals, int depth) {
    using Type = OrderedJson::value_t;
    switch (value.type()) {
      case Type::object:
        Object(value, depth);
        break;
      case Type::array:
        Array(value, decimals, depth);
        break;
      case Type::string:
        out_ += JsonString(value.get_ref<const std::string&>());
        break;
      case Type::boolean:
        out_ += value.get<bool>() ? "true" : "false";
        break;
      case Type::number_integer:
        out_ += std::to_string(value.get<std::int64_t>());
        break;
      case Type::number_unsigned:
        out_ += std::to_string(value.get<std::uint64_t>());
        break;
      case Type::number_float: {
        const double x = value.get<double>();
        out_ += decimals < 0 ? FormatShortest(x) : FormatFixed(x, decimals);
        break;
      }
      case Type::null:
        out_ += "null";
        break;
      case Type::binary:
      case Type::discarded:
        internal::CheckFailed("WriteJson: no binary or discarded value in a document", __FILE__,
                              __LINE__);
    }
  }

 private:
  void NewLine(int depth) {
    out_ += '\n';
    out_.append(static_cast<std::size_t>(depth * kIndent), ' ');
  }

  void Object(const OrderedJson& object, int depth) {
    if (object.empty()) {
      out_ += "{}";
      return;
    }
    out_ += '{';
    bool first = true;
    for (const auto& [key, member] : object.items()) {
      if (!first) out_ += ',';
      first = false;
      NewLine(depth + 1);
      out_ += JsonString(key);
      out_ += ": ";
      Value(member, numbers_.Decimals(key), depth + 1);
    }
    NewLine(depth);
    out_ += '}';
  }

  void Array(const OrderedJson& array, int decimals, int depth) {
    if (array.empty()) {
      out_ += "[]";
      return;
    }
    bool numbers_only = true;
    for (const OrderedJson& element : array) numbers_only = numbers_only && element.is_number();
    out_ += '[';
    bool first = true;
    for (const OrderedJson& element : array) {
      if (!first) out_ += numbers_only ? ", " : ",";
      first = false;
      if (!numbers_only) NewLine(depth + 1);
      Value(element, decimals, depth + 1);
    }
    if (!numbers_only) NewLine(depth);
    out_ += ']';
  }

  const JsonNumbers& numbers_;
  std::string& out_;
};

}  // namespace

JsonNumbers::JsonNumbers(std::initializer_list<std::pair<std::string_view, int>> fixed) {
  for (const auto& [key, decimals] : fixed) {
    WORKCELL_CHECK(decimals >= 0);
    fixed_.emplace_back(std::string(key), decimals);
  }
}

int JsonNumbers::Decimals(std::string_view key) const {
  for (const auto& [name, decimals] : fixed_) {
    if (name == key) return decimals;
  }
  return -1;
}

std::string WriteJson(const OrderedJson& document, const JsonNumbers& numbers) {
  std::string out;
  Writer(numbers, &out).Value(document, -1, 0);
  out += '\n';
  return out;
}

std::string ValidUtf8(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t k = 0; k < text.size();) {
    const int length = SequenceLength(text, k);
    if (length < 0) {
      out += kReplacement;
      k += static_cast<std::size_t>(-length);
    } else {
      out.append(text, k, static_cast<std::size_t>(length));
      k += static_cast<std::size_t>(length);
    }
  }
  return out;
}

std::string JsonString(std::string_view text) {
  std::string out;
  out.reserve(text.size() + 2);
  out += '"';
  for (const char c : ValidUtf8(text)) {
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
          static constexpr char kHex[] = "0123456789abcdef";
          out += "\\u00";
          out += kHex[(c >> 4) & 0xF];
          out += kHex[c & 0xF];
        } else {
          out += c;  // ASCII, or a byte of a well-formed multi-byte sequence
        }
    }
  }
  out += '"';
  return out;
}

}  // namespace workcell::io
