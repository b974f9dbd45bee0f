#include "json_writer.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace workcell::io {
namespace {

TEST(JsonWriterTest, NumbersAreShortestAndStable) {
  EXPECT_EQ(FormatShortest(0.5), "0.5");
  EXPECT_EQ(FormatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(FormatShortest(-0.0), "0");
  EXPECT_EQ(FormatShortest(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(FormatFixed(0.25, 6), "0.25");
  EXPECT_EQ(FormatFixed(2.0, 6), "2");
  EXPECT_EQ(FormatFixed(-0.0000001, 6), "0");
  EXPECT_EQ(FormatFixed(1.2345678, 3), "1.235");
}

TEST(JsonWriterTest, WritesNestedStructures) {
  JsonWriter json(0);
  json.BeginObject();
  json.Key("name").String("a \"quoted\"\nline");
  json.Key("list").BeginArray().Integer(1).Bool(false).EndArray();
  json.Key("row").NumberRow({1.5, 2.0}, 3);
  json.Key("empty").BeginObject().EndObject();
  json.EndObject();
  EXPECT_EQ(json.str(),
            "{\"name\": \"a \\\"quoted\\\"\\nline\",\"list\": [1,false],\"row\": [1.5, 2],"
            "\"empty\": {}}");
}

TEST(JsonWriterTest, IndentsOneValuePerLine) {
  JsonWriter json(2);
  json.BeginObject().Key("a").Integer(1).Key("b").BeginArray().Number(0.5).EndArray().EndObject();
  EXPECT_EQ(json.str(), "{\n  \"a\": 1,\n  \"b\": [\n    0.5\n  ]\n}\n");
}

}  // namespace
}  // namespace workcell::io
