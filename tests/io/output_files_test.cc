#include "workcell/io/output_files.h"

#include <gtest/gtest.h>
#include <sys/mount.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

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
  // No staging folder, previous set or lock file is left beside it.
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename(), "out") << e.path();
  }
}

TEST_F(OutputSetTest, TheListingNamesTheFilesInTheOrderTheyWereWritten) {
  const fs::path out = dir_ / "out";
  OutputSet set(out.string());
  set.Write("a.json", "{}\n");
  std::ofstream(set.Path("c.glb")) << "glTF";
  set.Write("b.svg", "<svg/>\n");
  const std::string listing = (out / "a.json").string() + ", c.glb and b.svg";
  EXPECT_EQ(set.Listing(), listing);
  set.Commit();
  EXPECT_EQ(set.Listing(), listing);
  OutputSet one((dir_ / "one").string());
  one.Write("hpa.json", "{}\n");
  EXPECT_EQ(one.Listing(), (dir_ / "one" / "hpa.json").string());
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
  // What two killed runs left: one staged half a set (its marker inside), the other had swapped
  // and held the old set (its manifest inside).
  const std::pair<const char*, const char*> left[] = {{"999999998", ".workcell-staging"},
                                                      {"999999999", ".workcell-set"}};
  for (const auto& [pid, mark] : left) {
    const fs::path staging = dir_ / (std::string(".out.staging-") + pid);
    fs::create_directories(staging);
    std::ofstream(staging / "a.json") << "{\"run\": \"dead\"";
    std::ofstream(staging / mark) << "";
  }
  // A run killed between making its staging folder and marking it left it empty.
  fs::create_directories(dir_ / ".out.staging-999999997");
  // Another folder's staging is not this set's to remove, nor a user's entries of such names.
  fs::create_directories(dir_ / ".other.staging-999999999");
  fs::create_directories(dir_ / ".out.staging-mine");
  std::ofstream(dir_ / ".out.staging-mine" / "notes.txt") << "the user's";
  std::ofstream(dir_ / ".out.staging-file") << "the user's";
  WriteSet(out, "new");
  EXPECT_EQ(RunOf(out), "new");
  EXPECT_FALSE(fs::exists(dir_ / ".out.staging-999999998"));
  EXPECT_FALSE(fs::exists(dir_ / ".out.staging-999999999"));
  EXPECT_FALSE(fs::exists(dir_ / ".out.staging-999999997"));
  EXPECT_TRUE(fs::exists(dir_ / ".other.staging-999999999"));
  EXPECT_EQ(Slurp(dir_ / ".out.staging-mine" / "notes.txt"), "the user's");
  EXPECT_EQ(Slurp(dir_ / ".out.staging-file"), "the user's");
  // The committed set carries its manifest, not the staging marker.
  EXPECT_TRUE(fs::exists(out / ".workcell-set"));
  EXPECT_FALSE(fs::exists(out / ".workcell-staging"));
}

TEST_F(OutputSetTest, AUserFolderNamedLikeAnOutputFileIsNotReplaced) {
  const fs::path out = dir_ / "out";
  WriteSet(out, "old");
  fs::remove(out / "b.svg");
  fs::create_directories(out / "b.svg");
  std::ofstream(out / "b.svg" / "keep.txt") << "the user's";
  const std::string message = ErrorOf([&] { WriteSet(out, "new"); });
  EXPECT_TRUE(Has(message, "holds files workcell did not write there")) << message;
  EXPECT_EQ(Slurp(out / "b.svg" / "keep.txt"), "the user's");
}

TEST_F(OutputSetTest, ASymbolicLinkIsFollowedUnderOneLock) {
  const fs::path real = dir_ / "real", link = dir_ / "link";
  WriteSet(real, "old");
  fs::create_directory_symlink(real, link);
  {
    OutputSet set(link.string());
    EXPECT_EQ(set.dir(), fs::canonical(real));
    // The real name is the same folder: refused while the link's run holds it.
    EXPECT_TRUE(Has(ErrorOf([&] { OutputSet other(real.string()); }), "another workcell run"));
    set.Write("a.json", "{\"run\": \"new\"}\n");
    set.Write("b.svg", "<svg>new</svg>\n");
    set.Commit();
  }
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(RunOf(real), "new");
  EXPECT_EQ(RunOf(link), "new");
  // A link to nothing is refused, naming its target.
  fs::create_directory_symlink(dir_ / "missing", dir_ / "dangling");
  const std::string message = ErrorOf([&] { OutputSet set((dir_ / "dangling").string()); });
  EXPECT_TRUE(Has(message, "a symbolic link to " + (dir_ / "missing").string())) << message;
  EXPECT_FALSE(fs::exists(dir_ / "missing"));
}

TEST_F(OutputSetTest, ARefusedRunLeavesNothingAndTheRootIsRefused) {
  std::ofstream(dir_ / "notes.txt") << "the user's own file";
  ErrorOf([&] { OutputSet set(dir_.string()); });
  const fs::path parent = dir_.parent_path();
  EXPECT_FALSE(fs::exists(parent / ("." + dir_.filename().string() + ".lock")));
  // A run that was not refused and ended without a commit leaves nothing either.
  { OutputSet set((dir_ / "out").string()); }
  for (const auto& e : fs::directory_iterator(dir_)) {
    EXPECT_EQ(e.path().filename(), "notes.txt") << e.path();
  }
  const std::string message = ErrorOf([&] { OutputSet set("/"); });
  EXPECT_TRUE(Has(message, "cannot write outputs to the root folder")) << message;
  EXPECT_FALSE(fs::exists("/..lock"));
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
  if (::geteuid() != 0 || ::mount("tmpfs", mount.c_str(), "tmpfs", 0, "size=64k") != 0) {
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
