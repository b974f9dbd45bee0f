#include "yaml_reader.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

class YamlReaderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("yaml_reader_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string Write(const std::string& text) {
    const std::string path = (dir_ / "f.yaml").string();
    std::ofstream(path) << text;
    return path;
  }
  // The message of the InputError `f` throws, or "" when it throws none.
  template <typename F>
  static std::string ErrorOf(F f) {
    try {
      f();
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(YamlReaderTest, MessagesNameFileLineKeyExpectedAndFound) {
  const std::string path = Write("a: 1\nb:\n  c: [1, 2]\n  d: text\n");
  const YamlReader dut(path, "test file");
  const YAML::Node b = dut.root()["b"];
  EXPECT_EQ(dut.Numbers(b["c"], "b.c", 2, 2.0), (std::vector<double>{2, 4}));
  const std::string message = ErrorOf([&] { dut.Number(b["d"], "b.d"); });
  EXPECT_TRUE(Has(message, path + ":4: b.d: expected a number")) << message;
  EXPECT_TRUE(Has(message, "'text'")) << message;
  EXPECT_TRUE(Has(ErrorOf([&] { dut.Numbers(b["c"], "b.c", 3); }), ":3: b.c:"));
  EXPECT_TRUE(Has(ErrorOf([&] { dut.Required(dut.root(), "z", "z"); }), "z"));
}

TEST_F(YamlReaderTest, UnknownAndDuplicateKeysAreErrors) {
  const YamlReader unknown(Write("a: 1\ncolour: red\n"), "test file");
  const std::string u = ErrorOf([&] { unknown.RequireMap(unknown.root(), "", {"a"}); });
  EXPECT_TRUE(Has(u, ":2: colour: unknown key (expected one of: a)")) << u;
  const YamlReader duplicate(Write("a: 1\nb: 2\na: 3\n"), "test file");
  const std::string d = ErrorOf([&] { duplicate.RequireMap(duplicate.root(), "", {"a", "b"}); });
  EXPECT_TRUE(Has(d, ":3: a: duplicate key")) << d;
}

TEST_F(YamlReaderTest, UnitsConvertToSi) {
  const YamlReader dut(Write("units: {length: mm, angle: rad}\n"), "test file");
  const Units units = dut.ReadUnits(dut.root());
  EXPECT_EQ(units.length, 0.001);
  EXPECT_EQ(units.angle, 1.0);
  const YamlReader defaults(Write("a: 1\n"), "test file");
  EXPECT_EQ(defaults.ReadUnits(defaults.root()).angle, std::numbers::pi / 180);
  const YamlReader bad(Write("units: {length: furlong}\n"), "test file");
  EXPECT_TRUE(Has(ErrorOf([&] { bad.ReadUnits(bad.root()); }), "furlong"));
}

TEST_F(YamlReaderTest, BadFilesAreInputErrors) {
  EXPECT_TRUE(Has(ErrorOf([&] { YamlReader((dir_ / "none.yaml").string(), "scene"); }),
                  "cannot open scene (no such file)"));
  EXPECT_TRUE(Has(ErrorOf([&] { YamlReader(dir_.string(), "scene"); }), "not a regular file"));
  EXPECT_TRUE(Has(ErrorOf([&] { YamlReader(Write("a: [1, 2\n"), "scene"); }), "not valid YAML"));
}

}  // namespace
}  // namespace workcell::io
