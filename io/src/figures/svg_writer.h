#pragma once

#include <Eigen/Core>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::io {

/// Decimals of every number the writer formats (FormatFixed: trailing zeros dropped): a
/// hundredth of an SVG unit is below what a viewer shows and keeps the files small.
inline constexpr int kSvgDecimals = 2;

/// `value` as the writer formats numbers: FormatFixed(value, kSvgDecimals).
std::string SvgNumber(double value);

/// Numbers separated by single spaces ("0 0 1010 560"), for viewBox and dash arrays.
std::string SvgNumbers(std::initializer_list<double> values);

/// A points attribute: "x,y " for each point, in the given order. The trailing space after the
/// last point is kept because the figures have always been written with it.
std::string SvgPoints(const std::vector<Eigen::Vector2d>& points);

/// Path data ("M 1 2 L 3 4 Z"): commands and numbers separated by single spaces.
class SvgPathData {
 public:
  SvgPathData& MoveTo(double x, double y);
  SvgPathData& LineTo(double x, double y);
  /// An elliptical arc to (x, y), with radii (rx, ry) and no x-axis rotation.
  SvgPathData& ArcTo(double rx, double ry, bool large_arc, bool sweep, double x, double y);
  SvgPathData& Close();

  const std::string& str() const { return d_; }

 private:
  void Command(char c);
  void Coordinate(double value);

  std::string d_;
};

/// One attribute: a name (an XML name, written as is) and its value, text or a number. Numbers
/// are formatted by SvgNumber; text is escaped when it is written.
struct SvgAttribute {
  SvgAttribute(std::string_view name, std::string_view value) : name(name), value(value) {}
  SvgAttribute(std::string_view name, const char* value) : name(name), value(value) {}
  SvgAttribute(std::string_view name, const std::string& value) : name(name), value(value) {}
  SvgAttribute(std::string_view name, const SvgPathData& path) : name(name), value(path.str()) {}
  SvgAttribute(std::string_view name, double value) : name(name), value(SvgNumber(value)) {}
  // Without it a literal 0 would be ambiguous between the number and a null `const char*`.
  SvgAttribute(std::string_view name, int value) : name(name), value(SvgNumber(value)) {}

  std::string_view name;
  std::string value;
};

using SvgAttributes = std::vector<SvgAttribute>;

/// The one place where the figures' markup is written: a streaming SVG document with escaping.
///
/// Every attribute value and every text is made valid XML on the way out: bytes that are not
/// valid UTF-8 become U+FFFD (each maximal invalid subsequence one replacement, as Unicode
/// recommends), control characters other than tab and newline are dropped (XML 1.0 forbids the
/// C0 ones; C1 and DEL are dropped too), the non-characters U+FFFE and U+FFFF become U+FFFD, and
/// the markup characters become entities: & < > in text, & < > " ' in attribute values (which
/// are always written between double quotes). Apostrophes and double quotes stay literal in
/// text, where XML allows them, so that figure text such as "cell's" reads as written.
///
/// The writer adds no whitespace between elements: Newline() ends a line where the figure wants
/// one, so that the files read one shape (or one legend entry) per line. Element and attribute
/// names come from the figures' code, never from input; a name that is not a plain XML name,
/// End() without an open element, and Finish() with one still open are programming errors
/// (WORKCELL_CHECK).
class SvgWriter {
 public:
  /// Opens the document: <svg xmlns="http://www.w3.org/2000/svg" ...attributes> and a newline.
  explicit SvgWriter(const SvgAttributes& attributes);

  /// An element without content: <name .../>.
  SvgWriter& Element(std::string_view name, const SvgAttributes& attributes);
  /// A <text> element with `text` as its content.
  SvgWriter& Text(const SvgAttributes& attributes, std::string_view text);
  /// A <title> child: the name a viewer shows as the tooltip of the enclosing element.
  SvgWriter& Title(std::string_view text);
  /// Opens an element for children (a <g>, or a shape that gets a Title); End() closes it.
  SvgWriter& Begin(std::string_view name, const SvgAttributes& attributes);
  /// Begin("g", attributes).
  SvgWriter& BeginGroup(const SvgAttributes& attributes) { return Begin("g", attributes); }
  /// Closes the element opened last.
  SvgWriter& End();
  SvgWriter& Newline();
  /// Adds attributes to the root <svg> element (after those it was opened with): for a size
  /// known only once the figure is drawn. The same names as OpenTag's checks; a name already on
  /// the root is a programming error (WORKCELL_CHECK).
  SvgWriter& RootAttributes(const SvgAttributes& attributes);

  /// Closes the document (</svg> and a newline) and returns it; the writer is then empty.
  std::string Finish();

 private:
  void OpenTag(std::string_view name, const SvgAttributes& attributes);
  void TextElement(std::string_view name, const SvgAttributes& attributes, std::string_view text);

  std::string out_;
  std::vector<std::string> open_;  // names of the open elements, innermost last
};

/// `text` as XML character data: valid UTF-8 (U+FFFD for invalid bytes), without control
/// characters other than tab and newline, with & < > as entities and, when `attribute` is true,
/// " and ' too. What SvgWriter writes for every text and attribute value.
std::string XmlEscape(std::string_view text, bool attribute);

}  // namespace workcell::io
