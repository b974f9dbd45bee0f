#include "svg_writer.h"

#include <cstdint>

#include "workcell/common/number_format.h"
#include "workcell/common/precondition.h"

namespace workcell::io {
namespace {

constexpr std::string_view kReplacement = "\xEF\xBF\xBD";  // U+FFFD in UTF-8

// Plain XML names only (ASCII letters, digits, '-', '.', '_', ':', not starting with a digit,
// '-' or '.'), which is all SVG needs; anything else would be a typo or input leaking into a name.
bool IsPlainName(std::string_view name) {
  if (name.empty()) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    const bool letter = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
    const bool other = (c >= '0' && c <= '9') || c == '-' || c == '.';
    if (!letter && !(other && i > 0)) return false;
  }
  return true;
}

void AppendAscii(std::string& out, char c, bool attribute) {
  switch (c) {
    case '&':
      out += "&amp;";
      return;
    case '<':
      out += "&lt;";
      return;
    // Only "]]>" needs it in text, but escaping every one is simpler and what the figures did.
    case '>':
      out += "&gt;";
      return;
    case '"':
      out += attribute ? "&quot;" : "\"";
      return;
    case '\'':
      out += attribute ? "&apos;" : "'";
      return;
    default:
      // XML 1.0 forbids the C0 controls but tab, newline and carriage return; a carriage return
      // would be read back as a newline anyway, and DEL is no text either.
      if ((static_cast<unsigned char>(c) >= 0x20 && c != 0x7F) || c == '\t' || c == '\n') out += c;
  }
}

void AppendEscaped(std::string& out, std::string_view text, bool attribute) {
  const std::size_t n = text.size();
  std::size_t i = 0;
  while (i < n) {
    const auto lead = static_cast<unsigned char>(text[i]);
    if (lead < 0x80) {
      AppendAscii(out, text[i], attribute);
      ++i;
      continue;
    }
    // The well-formed sequences of Unicode's table 3-7: the second byte's range depends on the
    // lead byte, which excludes overlong forms, surrogates and code points above U+10FFFF.
    int length = 0;
    unsigned char second_lo = 0x80, second_hi = 0xBF;
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
    } else if (lead == 0xE0) {
      length = 3;
      second_lo = 0xA0;
    } else if (lead == 0xED) {
      length = 3;
      second_hi = 0x9F;
    } else if (lead >= 0xE1 && lead <= 0xEF) {
      length = 3;
    } else if (lead == 0xF0) {
      length = 4;
      second_lo = 0x90;
    } else if (lead >= 0xF1 && lead <= 0xF3) {
      length = 4;
    } else if (lead == 0xF4) {
      length = 4;
      second_hi = 0x8F;
    }
    if (length == 0) {  // a continuation byte without a lead, C0, C1 or F5..FF
      out += kReplacement;
      ++i;
      continue;
    }
    std::uint32_t code = lead & (0x7F >> length);
    std::size_t j = i + 1;
    bool valid = true;
    for (int k = 1; k < length; ++k, ++j) {
      const unsigned char lo = k == 1 ? second_lo : 0x80, hi = k == 1 ? second_hi : 0xBF;
      if (j >= n || static_cast<unsigned char>(text[j]) < lo ||
          static_cast<unsigned char>(text[j]) > hi) {
        valid = false;
        break;
      }
      code = (code << 6) | (static_cast<unsigned char>(text[j]) & 0x3F);
    }
    // One replacement for the valid prefix of a broken sequence (Unicode's "maximal subpart");
    // the byte that broke it starts over.
    if (!valid) {
      out += kReplacement;
      i = j;
      continue;
    }
    if (code >= 0x80 && code <= 0x9F) {
      // C1 controls: allowed by XML 1.0 but no text; dropped like the C0 ones.
    } else if (code == 0xFFFE || code == 0xFFFF) {
      out += kReplacement;  // not XML characters
    } else {
      out.append(text.substr(i, j - i));
    }
    i = j;
  }
}

}  // namespace

std::string XmlEscape(std::string_view text, bool attribute) {
  std::string out;
  out.reserve(text.size());
  AppendEscaped(out, text, attribute);
  return out;
}

std::string SvgNumber(double value) { return FormatFixed(value, kSvgDecimals); }

std::string SvgNumbers(std::initializer_list<double> values) {
  std::string out;
  for (const double v : values) {
    if (!out.empty()) out += ' ';
    out += SvgNumber(v);
  }
  return out;
}

std::string SvgPoints(const std::vector<Eigen::Vector2d>& points) {
  std::string out;
  for (const Eigen::Vector2d& p : points) {
    out += SvgNumber(p.x());
    out += ',';
    out += SvgNumber(p.y());
    out += ' ';
  }
  return out;
}

void SvgPathData::Command(char c) {
  if (!d_.empty()) d_ += ' ';
  d_ += c;
}

void SvgPathData::Coordinate(double value) {
  d_ += ' ';
  d_ += SvgNumber(value);
}

SvgPathData& SvgPathData::MoveTo(double x, double y) {
  Command('M');
  Coordinate(x);
  Coordinate(y);
  return *this;
}

SvgPathData& SvgPathData::LineTo(double x, double y) {
  Command('L');
  Coordinate(x);
  Coordinate(y);
  return *this;
}

SvgPathData& SvgPathData::ArcTo(double rx, double ry, bool large_arc, bool sweep, double x,
                                double y) {
  Command('A');
  Coordinate(rx);
  Coordinate(ry);
  Coordinate(0);  // x-axis rotation
  Coordinate(large_arc ? 1 : 0);
  Coordinate(sweep ? 1 : 0);
  Coordinate(x);
  Coordinate(y);
  return *this;
}

SvgPathData& SvgPathData::Close() {
  Command('Z');
  return *this;
}

SvgWriter::SvgWriter(const SvgAttributes& attributes) {
  SvgAttributes root = {{"xmlns", "http://www.w3.org/2000/svg"}};
  root.insert(root.end(), attributes.begin(), attributes.end());
  Begin("svg", root);
  Newline();
}

void SvgWriter::OpenTag(std::string_view name, const SvgAttributes& attributes) {
  // Checked before anything is written, so that a failed check leaves the document as it was.
  WORKCELL_CHECK(IsPlainName(name));
  for (const SvgAttribute& a : attributes) WORKCELL_CHECK(IsPlainName(a.name));
  out_ += '<';
  out_ += name;
  for (const SvgAttribute& a : attributes) {
    out_ += ' ';
    out_ += a.name;
    out_ += "=\"";
    AppendEscaped(out_, a.value, true);
    out_ += '"';
  }
}

void SvgWriter::TextElement(std::string_view name, const SvgAttributes& attributes,
                            std::string_view text) {
  OpenTag(name, attributes);
  out_ += '>';
  AppendEscaped(out_, text, false);
  out_ += "</";
  out_ += name;
  out_ += '>';
}

SvgWriter& SvgWriter::Element(std::string_view name, const SvgAttributes& attributes) {
  OpenTag(name, attributes);
  out_ += "/>";
  return *this;
}

SvgWriter& SvgWriter::Text(const SvgAttributes& attributes, std::string_view text) {
  TextElement("text", attributes, text);
  return *this;
}

SvgWriter& SvgWriter::Title(std::string_view text) {
  TextElement("title", {}, text);
  return *this;
}

SvgWriter& SvgWriter::Begin(std::string_view name, const SvgAttributes& attributes) {
  OpenTag(name, attributes);
  out_ += '>';
  open_.emplace_back(name);
  return *this;
}

SvgWriter& SvgWriter::End() {
  // Only the document wrapper may close the root element.
  WORKCELL_CHECK(open_.size() > 1);
  out_ += "</";
  out_ += open_.back();
  out_ += '>';
  open_.pop_back();
  return *this;
}

SvgWriter& SvgWriter::Newline() {
  out_ += '\n';
  return *this;
}

SvgWriter& SvgWriter::RootAttributes(const SvgAttributes& attributes) {
  WORKCELL_CHECK(!open_.empty());
  // The root's open tag ends at the first '>': values are escaped, so none holds one.
  const std::size_t end = out_.find('>');
  const std::string_view root(out_.data(), end);
  std::string more;
  for (const SvgAttribute& a : attributes) {
    WORKCELL_CHECK(IsPlainName(a.name));
    // Appended, not " " + ...: GCC 12 warns of a false overlap there (-Wrestrict, bug 105651).
    std::string key(1, ' ');
    key += a.name;
    key += "=\"";
    WORKCELL_CHECK(root.find(key) == std::string_view::npos);
    more += ' ';
    more += a.name;
    more += "=\"";
    AppendEscaped(more, a.value, true);
    more += '"';
  }
  out_.insert(end, more);
  return *this;
}

std::string SvgWriter::Finish() {
  WORKCELL_CHECK(open_.size() == 1);
  out_ += "</svg>\n";
  open_.clear();
  std::string document;
  document.swap(out_);
  return document;
}

}  // namespace workcell::io
