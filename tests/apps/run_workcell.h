// What the end-to-end tests of the `workcell` command share: running it from the source folder
// with its output captured, and reading the files it writes.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace workcell::test {

/// A finished run of `workcell`: its exit code (-1 when it did not exit normally) and output.
struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

/// The bytes of a file ("" when it cannot be read).
inline std::string Slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline bool Has(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

/// How often `part` occurs in `text`, overlaps counted.
inline std::size_t Count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

/// An empty folder of the system's temporary folder, named after `name` and this process (test
/// programs that CTest runs in parallel do not share one).
inline std::filesystem::path ScratchDir(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("workcell_e2e_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

/// Runs `workcell ARGS` (a shell command line's words) from the source folder, so that ARGS may
/// name scenes/... and models/..., capturing stdout and stderr; stdin is /dev/null.
inline RunResult RunWorkcell(const std::string& args) {
  const std::filesystem::path dir = ScratchDir("capture");
  const std::string command = std::string("cd '") + WORKCELL_SOURCE_DIR + "' && '" +
                              WORKCELL_BINARY + "' " + args + " >'" + (dir / "out").string() +
                              "' 2>'" + (dir / "err").string() + "' </dev/null";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = Slurp(dir / "out");
  result.err = Slurp(dir / "err");
  return result;
}

}  // namespace workcell::test
