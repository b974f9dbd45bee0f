#pragma once

// A strict XML 1.0 well-formedness check for tests of the SVG figures, independent of the
// writer under test (it shares no code with io/src/figures/svg_writer.cc).
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::test {

namespace xml_detail {

// Decodes one UTF-8 character at `i` (advancing it); false for an invalid sequence. Overlong
// forms, surrogates and code points above U+10FFFF are invalid.
inline bool DecodeUtf8(std::string_view s, std::size_t& i, std::uint32_t& code) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  int extra = 0;
  if (b0 < 0x80) {
    code = b0;
  } else if ((b0 & 0xE0) == 0xC0) {
    code = b0 & 0x1F;
    extra = 1;
  } else if ((b0 & 0xF0) == 0xE0) {
    code = b0 & 0x0F;
    extra = 2;
  } else if ((b0 & 0xF8) == 0xF0) {
    code = b0 & 0x07;
    extra = 3;
  } else {
    return false;
  }
  if (extra > 0 && i + extra >= s.size()) return false;  // truncated
  for (int k = 1; k <= extra; ++k) {
    const auto b = static_cast<unsigned char>(s[i + k]);
    if ((b & 0xC0) != 0x80) return false;
    code = (code << 6) | (b & 0x3F);
  }
  static constexpr std::uint32_t kMin[] = {0, 0x80, 0x800, 0x10000};
  if (code < kMin[extra] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return false;
  i += extra + 1;
  return true;
}

// XML 1.0's Char production.
inline bool IsXmlChar(std::uint32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
         (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

// Name characters, simplified: ASCII as in XML 1.0, every non-ASCII byte accepted (the figures
// only use ASCII names, so this errs on the lenient side only where it does not matter).
inline bool IsNameStart(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':' ||
         static_cast<unsigned char>(c) >= 0x80;
}
inline bool IsNameChar(char c) {
  return IsNameStart(c) || (c >= '0' && c <= '9') || c == '-' || c == '.';
}
inline bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

class Checker {
 public:
  explicit Checker(std::string_view doc) : s_(doc) {}

  std::string Run() {
    // Characters first: valid UTF-8, only XML characters.
    for (std::size_t i = 0; i < s_.size();) {
      std::uint32_t c = 0;
      const std::size_t at = i;
      if (!DecodeUtf8(s_, i, c)) return Error(at, "invalid UTF-8");
      if (!IsXmlChar(c)) return Error(at, "character not allowed in XML");
    }
    SkipSpace();
    if (pos_ < s_.size() && s_.substr(pos_, 5) == "<?xml") {
      const std::size_t end = s_.find("?>", pos_);
      if (end == std::string_view::npos) return Error(pos_, "unterminated XML declaration");
      pos_ = end + 2;
    }
    SkipMisc();
    if (pos_ >= s_.size() || s_[pos_] != '<') return Error(pos_, "no root element");
    if (std::string e = Element(); !e.empty()) return e;
    SkipMisc();
    if (pos_ != s_.size()) return Error(pos_, "content after the root element");
    return "";
  }

 private:
  std::string Error(std::size_t at, const std::string& what) const {
    return what + " at byte " + std::to_string(at);
  }

  void SkipSpace() {
    while (pos_ < s_.size() && IsSpace(s_[pos_])) ++pos_;
  }

  // Whitespace and comments, outside the root element.
  void SkipMisc() {
    for (;;) {
      SkipSpace();
      if (s_.substr(pos_, 4) != "<!--") return;
      const std::size_t end = s_.find("-->", pos_ + 4);
      if (end == std::string_view::npos) return;
      pos_ = end + 3;
    }
  }

  bool Name(std::string& name) {
    if (pos_ >= s_.size() || !IsNameStart(s_[pos_])) return false;
    const std::size_t start = pos_;
    while (pos_ < s_.size() && IsNameChar(s_[pos_])) ++pos_;
    name = std::string(s_.substr(start, pos_ - start));
    return true;
  }

  // An entity or character reference at pos_ (which holds '&'): the five predefined entities
  // or &#N; / &#xH; naming an XML character.
  std::string Reference() {
    const std::size_t start = pos_;
    const std::size_t end = s_.find(';', pos_);
    if (end == std::string_view::npos || end - pos_ > 12) return Error(start, "bare '&'");
    const std::string_view ref = s_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    if (ref == "amp" || ref == "lt" || ref == "gt" || ref == "quot" || ref == "apos") return "";
    if (ref.size() >= 2 && ref[0] == '#') {
      const bool hex = ref[1] == 'x';
      const std::string_view digits = ref.substr(hex ? 2 : 1);
      if (digits.empty()) return Error(start, "empty character reference");
      std::uint32_t code = 0;
      for (const char c : digits) {
        int d = -1;
        if (c >= '0' && c <= '9') d = c - '0';
        if (hex && c >= 'a' && c <= 'f') d = c - 'a' + 10;
        if (hex && c >= 'A' && c <= 'F') d = c - 'A' + 10;
        if (d < 0) return Error(start, "bad character reference");
        code = code * (hex ? 16 : 10) + d;
        if (code > 0x10FFFF) return Error(start, "character reference out of range");
      }
      if (!IsXmlChar(code)) return Error(start, "reference to a character not allowed in XML");
      return "";
    }
    return Error(start, "undefined entity &" + std::string(ref) + ";");
  }

  // An element at pos_ (which holds '<'), its content and its end tag.
  std::string Element() {
    const std::size_t start = pos_;
    ++pos_;
    std::string name;
    if (!Name(name)) return Error(pos_, "bad element name");
    std::set<std::string> seen;
    for (;;) {
      const std::size_t before = pos_;
      SkipSpace();
      if (pos_ >= s_.size()) return Error(start, "unterminated start tag");
      if (s_.substr(pos_, 2) == "/>") {
        pos_ += 2;
        return "";
      }
      if (s_[pos_] == '>') {
        ++pos_;
        break;
      }
      if (pos_ == before) return Error(pos_, "attributes must be separated by whitespace");
      std::string attribute;
      if (!Name(attribute)) return Error(pos_, "bad attribute name");
      if (!seen.insert(attribute).second) return Error(pos_, "repeated attribute " + attribute);
      SkipSpace();
      if (pos_ >= s_.size() || s_[pos_] != '=') return Error(pos_, "attribute without '='");
      ++pos_;
      SkipSpace();
      if (pos_ >= s_.size() || (s_[pos_] != '"' && s_[pos_] != '\'')) {
        return Error(pos_, "unquoted attribute value");
      }
      const char quote = s_[pos_++];
      for (;;) {
        if (pos_ >= s_.size()) return Error(start, "unterminated attribute value");
        const char c = s_[pos_];
        if (c == quote) {
          ++pos_;
          break;
        }
        if (c == '<') return Error(pos_, "'<' in an attribute value");
        if (c == '&') {
          if (std::string e = Reference(); !e.empty()) return e;
        } else {
          ++pos_;
        }
      }
    }
    // Content: text, references, child elements, comments, CDATA; then the end tag.
    for (;;) {
      if (pos_ >= s_.size()) return Error(start, "element <" + name + "> not closed");
      const char c = s_[pos_];
      if (c == '&') {
        if (std::string e = Reference(); !e.empty()) return e;
      } else if (c == '<') {
        if (s_.substr(pos_, 2) == "</") {
          pos_ += 2;
          std::string end_name;
          if (!Name(end_name) || end_name != name) {
            return Error(pos_, "end tag does not match <" + name + ">");
          }
          SkipSpace();
          if (pos_ >= s_.size() || s_[pos_] != '>') return Error(pos_, "bad end tag");
          ++pos_;
          return "";
        }
        if (s_.substr(pos_, 4) == "<!--") {
          const std::size_t end = s_.find("-->", pos_ + 4);
          if (end == std::string_view::npos) return Error(pos_, "unterminated comment");
          pos_ = end + 3;
        } else if (s_.substr(pos_, 9) == "<![CDATA[") {
          const std::size_t end = s_.find("]]>", pos_ + 9);
          if (end == std::string_view::npos) return Error(pos_, "unterminated CDATA");
          pos_ = end + 3;
        } else if (std::string e = Element(); !e.empty()) {
          return e;
        }
      } else if (s_.substr(pos_, 3) == "]]>") {
        return Error(pos_, "']]>' in text");
      } else {
        ++pos_;
      }
    }
  }

  std::string_view s_;
  std::size_t pos_ = 0;
};

}  // namespace xml_detail

/// Empty when `doc` is a well-formed XML document (one root element; balanced, matching tags;
/// quoted attributes, none repeated; only the five predefined entities and numeric references to
/// XML characters; valid UTF-8 of XML characters only), else what is wrong and where. No DTD:
/// a document with <!DOCTYPE is rejected, which the figures never write.
inline std::string XmlWellFormedError(std::string_view doc) {
  return xml_detail::Checker(doc).Run();
}

/// Whether python3 with xml.dom.minidom can be run, for a second opinion.
inline bool HavePythonXml() {
  static const bool have = std::system("python3 -c 'import xml.dom.minidom' > /dev/null 2>&1") == 0;
  return have;
}

/// Whether python3's xml.dom.minidom parses `doc` (written to `file`); only when HavePythonXml().
inline bool PythonParsesXml(std::string_view doc, const std::string& file) {
  std::ofstream(file, std::ios::binary) << doc;
  const std::string command =
      "python3 -c 'import xml.dom.minidom,sys; xml.dom.minidom.parse(sys.argv[1])' '" + file +
      "' > /dev/null 2>&1";
  return std::system(command.c_str()) == 0;
}

}  // namespace workcell::test
