#include "workcell/io/output_files.h"

#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

std::string Slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream read;
  read << in.rdbuf();
  return read.str();
}

bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

// The InputError message of f(), or "" when it throws none.
template <typename F>
std::string ErrorOf(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class OutputSetTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("output_files_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  // A set of two files whose contents say which run wrote them.
  void WriteSet(const fs::path& out, const std::string& run) {
    OutputSet set(out.string());
    set.Write("a.json", "{\"run\": \"" + run + "\"}\n");
    set.Write("b.svg", "<svg>" + run + "</svg>\n");
    set.Commit();
  }
  // Both files are of one run, and which.
  std::string RunOf(const fs::path& out) {
    const std::string a = Slurp(out / "a.json"), b = Slurp(out / "b.svg");
    for (const std::string run : {"old", "new"}) {
      if (a == "{\"run\": \"" + run + "\"}\n" && b == "<svg>" + run + "</svg>\n") return run;
    }
    return "mixed: " + a + " / " + b;
  }
  fs::path dir_;
};

TEST_F(OutputSetTest, ACommittedSetReplacesThePreviousOneWhole) {
  const fs::path out = dir_ / "out";
  WriteSet(out, "old");
  EXPECT_EQ(RunOf(out), "old");
  {
    OutputSet set(out.string());
    set.Write("a.json", "{\"run\": \"new\"}\n");
    set.Write("b.svg", "<svg>new</svg>\n");
    EXPECT_EQ(RunOf(out), "old");  // nothing is in place before Commit
    set.Commit();
  }
  EXPECT_EQ(RunOf(out), "new");
  // No staging folder or previous set is left beside it.
  int entries = 0;
  for (const auto& e : fs::directory_iterator(dir_)) entries += e.path().filename() == "out" ? 0 : 1;
  EXPECT_EQ(entries, 1);  // the lock file
}

TEST_F(OutputSetTest, ARunThatFailsLeavesThePreviousSetUntouched) {
  const fs::path out = dir_ / "out";
  WriteSet(out, "old");
  try {
    OutputSet set(out.string());
    set.Write("a.json", "{\"run\": \"new\"}\n");
    throw InputError("the run fails half-way");
  } catch (const InputError&) {
  }
  EXPECT_EQ(RunOf(out), "old");
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_FALSE(Has(e.path().filename().string(), "staging")) << e.path();
  }
}

TEST_F(OutputSetTest, AKillDuringARunLeavesTheOldSetOrTheNewOne) {
  const fs::path out = dir_ / "out";
  WriteSet(out, "old");
  // kill -9 with the new set staged (the hook raises SIGKILL just before the swap), and once
  // during the write of a file.
  for (const bool before_commit : {true, false}) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      if (before_commit) ::setenv("WORKCELL_TEST_KILL_BEFORE_COMMIT", "1", 1);
      OutputSet set(out.string());
      set.Write("a.json", "{\"run\": \"new\"}\n");
      if (!before_commit) ::raise(SIGKILL);
      set.Write("b.svg", "<svg>new</svg>\n");
      set.Commit();
      ::_exit(0);
    }
    int status = 0;
    ::waitpid(child, &status, 0);
    ASSERT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    EXPECT_EQ(RunOf(out), "old");
  }
  // The killed runs' locks died with them: the next run goes ahead and replaces the set.
  WriteSet(out, "new");
  EXPECT_EQ(RunOf(out), "new");
}

TEST_F(OutputSetTest, TheNextRunRemovesTheStagingFoldersOfKilledRuns) {
  const fs::path out = dir_ / "out";
  WriteSet(out, "old");
  // What two killed runs left: one staged half a set, the other had swapped and held the old one.
  for (const char* pid : {"999999998", "999999999"}) {
    fs::create_directories(dir_ / (std::string(".out.staging-") + pid));
    std::ofstream(dir_ / (std::string(".out.staging-") + pid) / "a.json") << "{\"run\": \"dead\"";
  }
  // Another folder's staging is not this set's to remove.
  fs::create_directories(dir_ / ".other.staging-999999999");
  WriteSet(out, "new");
  EXPECT_EQ(RunOf(out), "new");
  EXPECT_FALSE(fs::exists(dir_ / ".out.staging-999999998"));
  EXPECT_FALSE(fs::exists(dir_ / ".out.staging-999999999"));
  EXPECT_TRUE(fs::exists(dir_ / ".other.staging-999999999"));
}

TEST_F(OutputSetTest, ASecondRunToTheSameFolderIsRefused) {
  const fs::path out = dir_ / "out";
  OutputSet first(out.string());
  const std::string message = ErrorOf([&] { OutputSet second(out.string()); });
  EXPECT_TRUE(Has(message, "another workcell run is writing to this folder")) << message;
  EXPECT_TRUE(Has(message, out.string())) << message;
  // Another process too (flock locks belong to the open file, not the thread).
  const pid_t child = ::fork();
  if (child == 0) {
    const std::string m = ErrorOf([&] { OutputSet second(out.string()); });
    ::_exit(Has(m, "another workcell run") ? 0 : 1);
  }
  int status = 0;
  ::waitpid(child, &status, 0);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
}

TEST_F(OutputSetTest, AFolderOfOtherFilesIsNotReplaced) {
  std::ofstream(dir_ / "notes.txt") << "the user's own file";
  const std::string message = ErrorOf([&] { OutputSet set(dir_.string()); });
  EXPECT_TRUE(Has(message, "holds files workcell did not write there")) << message;
  EXPECT_EQ(Slurp(dir_ / "notes.txt"), "the user's own file");
  std::ofstream(dir_ / "taken") << "x";
  EXPECT_TRUE(Has(ErrorOf([&] { OutputSet set((dir_ / "taken").string()); }),
                  "a file of that name exists"));
}

TEST_F(OutputSetTest, AFullDiskSaysSoAndLeavesNoPartialFile) {
  const fs::path mount = dir_ / "small";
  fs::create_directories(mount);
  if (::geteuid() != 0 ||
      ::mount("tmpfs", mount.c_str(), "tmpfs", 0, "size=64k") != 0) {
    GTEST_SKIP() << "cannot mount a 64 KB tmpfs here (needs root and mount(2)): the disk-full "
                    "case is not checked";
  }
  const fs::path out = mount / "out";
  WriteSet(out, "old");
  const std::string message = ErrorOf([&] {
    OutputSet set(out.string());
    set.Write("a.json", std::string(200 * 1024, 'x'));
    set.Commit();
  });
  EXPECT_TRUE(Has(message, "no space left on the device holding " + mount.string())) << message;
  EXPECT_TRUE(Has(message, "a.json")) << message;
  EXPECT_EQ(RunOf(out), "old");
  for (const auto& e : fs::directory_iterator(mount)) {
    EXPECT_FALSE(Has(e.path().filename().string(), "staging")) << e.path();
  }
  ::umount(mount.c_str());
}

}  // namespace
}  // namespace workcell::io
