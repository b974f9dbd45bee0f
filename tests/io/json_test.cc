#include "json.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

namespace workcell::io {
namespace {

// One value under key "x" of a one-member object, written on one line.
std::string Member(const OrderedJson& value, const JsonNumbers& numbers = {}) {
  OrderedJson doc;
  doc["x"] = value;
  const std::string text = WriteJson(doc, numbers);
  const std::string prefix = "{\n  \"x\": ", suffix = "\n}\n";
  EXPECT_EQ(text.substr(0, prefix.size()), prefix) << text;
  EXPECT_EQ(text.substr(text.size() - suffix.size()), suffix) << text;
  return text.substr(prefix.size(), text.size() - prefix.size() - suffix.size());
}

TEST(JsonTest, FloatsInShortestRoundTripForm) {
  EXPECT_EQ(Member(0.5), "0.5");
  EXPECT_EQ(Member(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(Member(60.0), "60");
  EXPECT_EQ(Member(1e-7), "1e-07");
  EXPECT_EQ(Member(1e-4), "1e-04");
  EXPECT_EQ(Member(1e300), "1e+300");
  EXPECT_EQ(Member(-1e300), "-1e+300");
  EXPECT_EQ(Member(-0.0), "0");
  EXPECT_EQ(Member(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(Member(std::numeric_limits<double>::infinity()), "null");
  EXPECT_EQ(Member(-std::numeric_limits<double>::infinity()), "null");
  // Reads back to the same double.
  const double x = 0.29346204216315164;
  EXPECT_EQ(std::stod(Member(x)), x);
}

TEST(JsonTest, FloatsUnderAListedKeyRoundedToItsDecimals) {
  const JsonNumbers six{{"x", 6}};
  EXPECT_EQ(Member(0.25, six), "0.25");
  EXPECT_EQ(Member(2.0, six), "2");
  EXPECT_EQ(Member(1.2345678, six), "1.234568");
  EXPECT_EQ(Member(-0.0000001, six), "0");  // rounds to zero: no "-0"
  EXPECT_EQ(Member(-0.0, six), "0");
  EXPECT_EQ(Member(1e-4, six), "0.0001");  // fixed notation, not 1e-04
  EXPECT_EQ(Member(100000.0, six), "100000");
  EXPECT_EQ(Member(std::numeric_limits<double>::quiet_NaN(), six), "null");
  EXPECT_EQ(Member(1.2345678, JsonNumbers{{"x", 3}}), "1.235");
  EXPECT_EQ(Member(7.6, JsonNumbers{{"x", 0}}), "8");
  // 1e300 has no decimals to round: its shortest form, a valid number that reads back.
  const std::string huge = Member(1e300, six);
  EXPECT_EQ(huge, "1e+300");
  EXPECT_EQ(std::stod(huge), 1e300);
  EXPECT_EQ(nlohmann::json::parse(huge).get<double>(), 1e300);
  // Another key keeps the shortest form; integers stay integers under a listed key.
  EXPECT_EQ(Member(0.1234567, JsonNumbers{{"y", 3}}), "0.1234567");
  EXPECT_EQ(Member(3, six), "3");
}

TEST(JsonTest, TheNearestKeyDecidesInsideListsAndObjects) {
  OrderedJson doc;
  doc["rough"] = OrderedJson::array({OrderedJson::array({0.1234567, 1.0})});
  doc["outer"]["rough"] = OrderedJson::array({0.1234567});
  doc["outer"]["other"] = 0.1234567;
  EXPECT_EQ(WriteJson(doc, JsonNumbers{{"rough", 3}}),
            "{\n"
            "  \"rough\": [\n"
            "    [0.123, 1]\n"
            "  ],\n"
            "  \"outer\": {\n"
            "    \"rough\": [0.123],\n"
            "    \"other\": 0.1234567\n"
            "  }\n"
            "}\n");
}

TEST(JsonTest, IntegersBooleansAndNull) {
  EXPECT_EQ(Member(std::int64_t{-5000000000}), "-5000000000");
  EXPECT_EQ(Member(std::numeric_limits<std::uint64_t>::max()), "18446744073709551615");
  EXPECT_EQ(Member(true), "true");
  EXPECT_EQ(Member(false), "false");
  EXPECT_EQ(Member(nullptr), "null");
}

TEST(JsonTest, LayoutOneMemberPerLineAndNumberRowsOnOne) {
  OrderedJson doc;
  doc["b"] = 1;  // insertion order, not sorted
  doc["a"] = OrderedJson::array({1.5, 2, -3});
  doc["names"] = OrderedJson::array({"x", "y"});
  doc["mixed"] = OrderedJson::array({1, "x"});
  doc["empty_list"] = OrderedJson::array();
  doc["empty_object"] = OrderedJson::object();
  doc["rows"] = OrderedJson::array({OrderedJson::array({1, 2}), OrderedJson::array({3, 4})});
  EXPECT_EQ(WriteJson(doc),
            "{\n"
            "  \"b\": 1,\n"
            "  \"a\": [1.5, 2, -3],\n"
            "  \"names\": [\n"
            "    \"x\",\n"
            "    \"y\"\n"
            "  ],\n"
            "  \"mixed\": [\n"
            "    1,\n"
            "    \"x\"\n"
            "  ],\n"
            "  \"empty_list\": [],\n"
            "  \"empty_object\": {},\n"
            "  \"rows\": [\n"
            "    [1, 2],\n"
            "    [3, 4]\n"
            "  ]\n"
            "}\n");
  EXPECT_EQ(WriteJson(OrderedJson::object()), "{}\n");
}

TEST(JsonTest, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(JsonString("a \"quoted\"\nline\twith \\"), "\"a \\\"quoted\\\"\\nline\\twith \\\\\"");
  EXPECT_EQ(JsonString(std::string("\r\b\f\x01\x1f", 5)),
            "\"\\u000d\\u0008\\u000c\\u0001\\u001f\"");
  EXPECT_EQ(JsonString(std::string("nul\0byte", 8)), "\"nul\\u0000byte\"");
  EXPECT_EQ(JsonString("/ and \x7f stay"), "\"/ and \x7f stay\"");
  EXPECT_EQ(JsonString(""), "\"\"");
  // Keys too.
  OrderedJson doc;
  doc["a\"b"] = "c";
  EXPECT_EQ(WriteJson(doc), "{\n  \"a\\\"b\": \"c\"\n}\n");
}

TEST(JsonTest, KeepsValidUtf8AndRepairsInvalidBytes) {
  // Well-formed: 2, 3 and 4 byte sequences, the largest code point, U+FFFD itself.
  const std::string valid =
      "M\xC3\xBCller \xE2\x82\xAC \xF0\x9F\xA4\x96 \xF4\x8F\xBF\xBF \xEF\xBF\xBD";
  EXPECT_EQ(ValidUtf8(valid), valid);
  EXPECT_EQ(JsonString(valid), "\"" + valid + "\"");
  const std::string fffd = "\xEF\xBF\xBD";
  // A Latin-1 name: each byte >= 0x80 that cannot start a sequence is replaced.
  EXPECT_EQ(JsonString("M\xFCller"), "\"M" + fffd + "ller\"");
  EXPECT_EQ(ValidUtf8("\xC0\xAF"), fffd + fffd);             // overlong '/', C0 never valid
  EXPECT_EQ(ValidUtf8("\xE0\x80\xAF"), fffd + fffd + fffd);  // overlong 3-byte form
  EXPECT_EQ(ValidUtf8("\xED\xA0\x80"), fffd + fffd + fffd);  // an encoded surrogate
  EXPECT_EQ(ValidUtf8("\xF4\x90\x80\x80"), fffd + fffd + fffd + fffd);  // above U+10FFFF
  EXPECT_EQ(ValidUtf8("\xF5"), fffd);
  EXPECT_EQ(ValidUtf8("\x80"), fffd);  // a lone continuation byte
  // A truncated sequence is one maximal subpart: one U+FFFD, and the next character survives.
  EXPECT_EQ(ValidUtf8("a\xE2\x82"
                      "b"),
            "a" + fffd + "b");
  EXPECT_EQ(ValidUtf8("a\xF0\x9F\xA4"), "a" + fffd);
  EXPECT_EQ(ValidUtf8("\xC3"), fffd);
  // What the serializer writes parses as JSON (nlohmann rejects invalid UTF-8).
  OrderedJson doc;
  doc["robot"] = std::string("Roboter \xE4\xF6\xFC \xC3\x28 \xED\xBF\xBF\x01");
  const std::string text = WriteJson(doc);
  const nlohmann::json parsed = nlohmann::json::parse(text);
  EXPECT_EQ(parsed["robot"].get<std::string>(),
            "Roboter " + fffd + fffd + fffd + " " + fffd + "( " + fffd + fffd + fffd + "\x01");
}

}  // namespace
}  // namespace workcell::io
