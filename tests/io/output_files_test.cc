#include "workcell/io/output_files.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

class OutputFilesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("output_files_test_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
    fs::remove_all(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(OutputFilesTest, CreatesNestedFoldersAndWritesBytes) {
  const fs::path out = PrepareOutputDir((dir_ / "a/b").string());
  EXPECT_TRUE(fs::is_directory(out));
  const std::string text = std::string("line\n\0binary", 12);
  WriteTextFile(out / "f.txt", text);
  std::ifstream in(out / "f.txt", std::ios::binary);
  std::stringstream read;
  read << in.rdbuf();
  EXPECT_EQ(read.str(), text);
}

TEST_F(OutputFilesTest, AFileInTheWayIsBadInputNamingIt) {
  fs::create_directories(dir_);
  std::ofstream(dir_ / "taken") << "x";
  try {
    PrepareOutputDir((dir_ / "taken").string());
    FAIL() << "a file was taken for a folder";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("taken: cannot create output directory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(WriteTextFile(dir_ / "missing" / "f.txt", "x"), InputError);
}

}  // namespace
}  // namespace workcell::io
