#include "figures/svg_writer.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>
#include <string>

#include "xml_well_formed.h"

namespace workcell::io {
namespace {

const std::string kFffd = "\xEF\xBF\xBD";  // U+FFFD

TEST(SvgWriterTest, EscapesMarkupInTextAndAttributes) {
  EXPECT_EQ(XmlEscape("a&b <c> \"d\" 'e'", false), "a&amp;b &lt;c&gt; \"d\" 'e'");
  EXPECT_EQ(XmlEscape("a&b <c> \"d\" 'e'", true), "a&amp;b &lt;c&gt; &quot;d&quot; &apos;e&apos;");
  // Already escaped text is escaped again: the writer takes text, never markup.
  EXPECT_EQ(XmlEscape("&amp;", false), "&amp;amp;");
  EXPECT_EQ(XmlEscape("]]>", false), "]]&gt;");
}

TEST(SvgWriterTest, RepairsUtf8AsUnicodeRecommends) {
  // Valid sequences of every length pass unchanged.
  EXPECT_EQ(XmlEscape("caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80", false),
            "caf\xC3\xA9 \xE2\x82\xAC \xF0\x9F\x98\x80");
  // A Latin-1 byte, as a name read from a Latin-1 file would bring.
  EXPECT_EQ(XmlEscape("caf\xE9", false), "caf" + kFffd);
  // One replacement per maximal invalid subsequence (what Python's "replace" gives too).
  EXPECT_EQ(XmlEscape("\xC0\xAF", false), kFffd + kFffd);                          // overlong '/'
  EXPECT_EQ(XmlEscape("\xED\xA0\x80", false), kFffd + kFffd + kFffd);              // a surrogate
  EXPECT_EQ(XmlEscape("\xF4\x90\x80\x80", false), kFffd + kFffd + kFffd + kFffd);  // > U+10FFFF
  EXPECT_EQ(XmlEscape("\xE2\x82"
                      "A",
                      false),
            kFffd + "A");                                     // truncated, then ASCII
  EXPECT_EQ(XmlEscape("x\xF0\x9F\x98", false), "x" + kFffd);  // truncated at the end
  EXPECT_EQ(XmlEscape("\xFF\xFE", false), kFffd + kFffd);
  EXPECT_EQ(XmlEscape("\x80", false), kFffd);  // lone continuation
  // U+FFFE and U+FFFF are valid UTF-8 but not XML characters.
  EXPECT_EQ(XmlEscape("\xEF\xBF\xBE\xEF\xBF\xBF", false), kFffd + kFffd);
}

TEST(SvgWriterTest, DropsControlCharacters) {
  EXPECT_EQ(XmlEscape(std::string("a\x01\x1F\x7F"
                                  "b\tc\nd\re",
                                  11),
                      false),
            "ab\tc\nde");
  EXPECT_EQ(XmlEscape(std::string("nul\0!", 5), true), "nul!");
  EXPECT_EQ(XmlEscape("next\xC2\x85line", false), "nextline");  // U+0085, a C1 control
  EXPECT_EQ(XmlEscape("\xC2\xA0", false), "\xC2\xA0");          // U+00A0 is text
}

TEST(SvgWriterTest, FormatsNumbersWithTwoDecimals) {
  EXPECT_EQ(SvgNumber(2.0), "2");
  EXPECT_EQ(SvgNumber(1.234), "1.23");
  EXPECT_EQ(SvgNumber(-0.001), "0");
  EXPECT_EQ(SvgNumbers({0, 0, 10.5, 3.127}), "0 0 10.5 3.13");
  EXPECT_EQ(SvgPoints({{1, 2}, {3.456, -4}}), "1,2 3.46,-4 ");
  EXPECT_EQ(SvgPathData().MoveTo(1, 2).LineTo(3, 4).ArcTo(5, 5, true, false, 6, 7).Close().str(),
            "M 1 2 L 3 4 A 5 5 0 1 0 6 7 Z");
}

TEST(SvgWriterTest, WritesTheDocumentStructure) {
  SvgWriter svg({{"width", 100}, {"height", 50.5}, {"font-family", "sans-serif"}});
  svg.Element("rect", {{"width", "100%"}, {"fill", "white"}}).Newline();
  svg.BeginGroup({{"stroke", "black"}}).Newline();
  svg.Element("line", {{"x1", 0}, {"y1", 1.005}});
  svg.Text({{"x", 3}, {"text-anchor", "end"}}, "a < b").Newline();
  svg.End().Newline();
  svg.Begin("polygon", {{"points", SvgPoints({{0, 0}, {1, 1}})}}).Title("R&D's \"cell\"").End();
  svg.Newline();
  EXPECT_EQ(svg.Finish(),
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50.5\" "
            "font-family=\"sans-serif\">\n"
            "<rect width=\"100%\" fill=\"white\"/>\n"
            "<g stroke=\"black\">\n"
            "<line x1=\"0\" y1=\"1\"/><text x=\"3\" text-anchor=\"end\">a &lt; b</text>\n"
            "</g>\n"
            "<polygon points=\"0,0 1,1 \"><title>R&amp;D's \"cell\"</title></polygon>\n"
            "</svg>\n");
}

TEST(SvgWriterTest, RootAttributesJoinTheRootAfterTheFigureIsDrawn) {
  SvgWriter svg({{"width", 100}});
  svg.Text({{"x", 1}}, "a > b").Newline();
  svg.RootAttributes({{"height", 42.126}, {"data-note", "R&D \"x\""}});
  EXPECT_EQ(svg.Finish(),
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"42.13\" "
            "data-note=\"R&amp;D &quot;x&quot;\">\n"
            "<text x=\"1\">a &gt; b</text>\n"
            "</svg>\n");
  SvgWriter twice({{"width", 1}});
  EXPECT_THROW(twice.RootAttributes({{"width", 2}}), std::logic_error);  // already there
  EXPECT_THROW(twice.RootAttributes({{"bad name", 2}}), std::logic_error);
}

TEST(SvgWriterTest, EscapesEveryValueAndText) {
  const std::string nasty = "\"/><script>&x;</script><a b='";
  SvgWriter svg({{"data-name", nasty}});
  svg.Element("rect", {{"fill", nasty}, {"d", "caf\xE9"}});
  svg.Text({{"x", nasty}}, nasty);
  svg.Begin("g", {}).Title(nasty + "\x01\xFF").End();
  const std::string doc = svg.Finish();
  EXPECT_EQ(doc.find("<script"), std::string::npos);
  EXPECT_EQ(test::XmlWellFormedError(doc), "") << doc;
}

TEST(SvgWriterTest, AnyBytesGiveWellFormedXml) {
  // Random bytes, biased to markup characters, controls and UTF-8 lead and continuation bytes.
  std::mt19937 random(7);
  const std::string alphabet =
      "&<>\"';#x\t\n\r\x01\x7F\x80\xBF\xC2\xC3\xE0\xED\xEF\xF0\xF4\xF5\xFF ab";
  for (int trial = 0; trial < 500; ++trial) {
    std::string text;
    const int length = static_cast<int>(random() % 24);
    for (int k = 0; k < length; ++k) text += alphabet[random() % alphabet.size()];
    SvgWriter svg({{"width", 1}});
    svg.Element("rect", {{"fill", text}});
    svg.Text({{"font-family", text}}, text);
    const std::string doc = svg.Finish();
    ASSERT_EQ(test::XmlWellFormedError(doc), "")
        << "input bytes: " << ::testing::PrintToString(text);
  }
}

TEST(SvgWriterTest, MisuseIsAProgrammingError) {
  SvgWriter svg({});
  EXPECT_THROW(svg.End(), std::logic_error);  // the root is closed by Finish only
  EXPECT_THROW(svg.Element("bad name", {}), std::logic_error);
  EXPECT_THROW(svg.Element("rect", {{"x=\"1\" y", 2}}), std::logic_error);
  svg.BeginGroup({});
  EXPECT_THROW(svg.Finish(), std::logic_error);  // the group is still open
  svg.End();
  EXPECT_EQ(svg.Finish(), "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<g></g></svg>\n");
}

}  // namespace
}  // namespace workcell::io
