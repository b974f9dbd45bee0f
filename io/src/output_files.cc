#include "workcell/io/output_files.h"

#include <fcntl.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <set>
#include <string>
#include <system_error>
#include <vector>

#include "workcell/common/input_error.h"

namespace workcell::io {
namespace {

namespace fs = std::filesystem;

// Lists a set's files inside its folder, so that the next run knows the folder is its own.
constexpr char kManifest[] = ".workcell-set";

// The mount point of the file system holding `path`: the last ancestor on the same device.
std::string MountPoint(const fs::path& path) {
  std::error_code ec;
  fs::path p = fs::absolute(path, ec).lexically_normal();
  while (!p.empty() && !fs::exists(p, ec)) p = p.parent_path();
  struct stat st {};
  if (p.empty() || ::stat(p.c_str(), &st) != 0) return "/";
  const dev_t dev = st.st_dev;
  while (p.has_parent_path() && p.parent_path() != p) {
    struct stat up {};
    if (::stat(p.parent_path().c_str(), &up) != 0 || up.st_dev != dev) break;
    p = p.parent_path();
  }
  return p.string();
}

[[noreturn]] void FailWrite(const fs::path& path, int error) {
  if (error == ENOSPC || error == EDQUOT) {
    throw InputError("no space left on the device holding " + MountPoint(path) + " writing " +
                     path.string());
  }
  throw InputError(path.string() + ": cannot write file (" + std::strerror(error) + ")");
}

// Marks a staging folder as this tool's (removed before the commit: the manifest marks a set).
constexpr char kStagingMarker[] = ".workcell-staging";

// `dir` holds only what a previous set wrote: its manifest's files and the manifest, each a
// plain file (a user's folder named like an output file is not ours).
bool OnlyOurFiles(const fs::path& dir) {
  std::set<std::string> ours = {kManifest};
  std::ifstream manifest(dir / kManifest);
  for (std::string line; std::getline(manifest, line);) ours.insert(line);
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    if (!ours.count(entry.path().filename().string())) return false;
    if (!fs::is_regular_file(entry.symlink_status(ec))) return false;
  }
  return !ec;
}

// Tests only: WORKCELL_TEST_KILL_AFTER_FILE=K kills the process (SIGKILL) as soon as the set's
// first K files are written, to check what a kill -9 mid-run leaves behind.
void KillHookAfterFiles(std::size_t written) {
  const char* hook = std::getenv("WORKCELL_TEST_KILL_AFTER_FILE");
  if (hook == nullptr || *hook == '\0') return;
  char* end = nullptr;
  const unsigned long long k = std::strtoull(hook, &end, 10);
  if (*end == '\0' && k == written) ::raise(SIGKILL);
}

// Removes a set's folder (a staging folder, or the previous set after the swap) with its
// marker and manifest last, so that a run killed while removing it leaves a folder that
// RemoveStaleStaging still knows as the tool's own (marked, or empty).
void RemoveSetFolder(const fs::path& dir, std::error_code& ec) {
  std::vector<fs::path> rest;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string file = entry.path().filename().string();
    if (file != kManifest && file != kStagingMarker) rest.push_back(entry.path());
  }
  for (const fs::path& p : rest) fs::remove_all(p, ec);
  fs::remove_all(dir, ec);
}

// Removes the staging folders `.NAME.staging-PID` that runs killed before or during their commit
// left beside `dir` (a kill after the swap leaves the previous set there): folders, not links,
// holding the staging marker or a set's manifest, or empty (a run killed between making its
// staging folder and writing the marker into it); a user's entry of that name with anything in
// it stays. Called with the folder's lock held, so that no live run owns any of them.
void RemoveStaleStaging(const fs::path& parent, const std::string& name) {
  const std::string prefix = "." + name + ".staging-";
  std::error_code ec;
  std::vector<fs::path> stale;
  for (const auto& entry : fs::directory_iterator(parent, ec)) {
    const fs::path& p = entry.path();
    if (p.filename().string().rfind(prefix, 0) != 0) continue;
    if (!fs::is_directory(entry.symlink_status(ec))) continue;
    if (fs::exists(p / kStagingMarker, ec) || fs::exists(p / kManifest, ec) ||
        fs::is_empty(p, ec)) {
      stale.push_back(p);
    }
  }
  // Marker and manifest last: a run killed while removing one leaves it known as stale still.
  for (const fs::path& p : stale) RemoveSetFolder(p, ec);
}

// Opens and locks `lock` (created if missing): the descriptor, or -1 when another run holds it.
// The lock file is removed by its holder at the end of the run, so a lock taken on a file that
// was removed (or replaced) meanwhile is no lock: taken again on the file now at the path.
int LockFile(const fs::path& lock, const fs::path& dir) {
  for (;;) {
    const int fd = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd < 0) {
      throw InputError(dir.string() + ": cannot create output directory (cannot open its lock " +
                       lock.string() + ": " + std::strerror(errno) + ")");
    }
    if (::flock(fd, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd);
      return -1;
    }
    struct stat held {
    }, at_path{};
    if (::fstat(fd, &held) == 0 && ::stat(lock.c_str(), &at_path) == 0 &&
        held.st_dev == at_path.st_dev && held.st_ino == at_path.st_ino) {
      return fd;
    }
    ::close(fd);
  }
}

}  // namespace

void WriteTextFile(const fs::path& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) FailWrite(path, errno);
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const int error = n < 0 ? errno : ENOSPC;
      ::close(fd);
      FailWrite(path, error);
    }
    done += static_cast<std::size_t>(n);
  }
  if (::fsync(fd) != 0 && errno != EINVAL) {
    const int error = errno;
    ::close(fd);
    FailWrite(path, error);
  }
  if (::close(fd) != 0) FailWrite(path, errno);
}

OutputSet::OutputSet(const std::string& dir) : dir_(fs::path(dir).lexically_normal()) {
  std::error_code ec;
  if (dir_.empty() || dir_ == "." || dir_ == "..") dir_ = fs::absolute(dir_, ec).lexically_normal();
  if (dir_.filename().empty()) dir_ = dir_.parent_path();  // "out/" -> "out"
  if (dir_.filename().empty()) {  // "/": no folder beside which to stage and swap
    throw InputError(dir_.string() +
                     ": cannot write outputs to the root folder (a set replaces "
                     "its folder whole); choose a folder inside it");
  }
  fs::path parent = dir_.has_parent_path() ? dir_.parent_path() : fs::path(".");
  std::string name = dir_.filename().string();
  fs::create_directories(parent, ec);
  if (ec || !fs::is_directory(parent, ec)) {
    throw InputError(dir_.string() + ": cannot create output directory (" +
                     (ec ? ec.message() : std::string("not a folder: ") + parent.string()) + ")");
  }
  // One name for the folder, so that every name of it takes the same lock: the parent's real
  // path, and a symbolic link's target (the set is written there; the link stays).
  parent = fs::canonical(parent, ec);
  if (ec)
    throw InputError(dir_.string() + ": cannot create output directory (" + ec.message() + ")");
  if (fs::is_symlink(fs::symlink_status(parent / name, ec))) {
    const fs::path target = fs::canonical(parent / name, ec);
    if (ec || !fs::is_directory(target, ec)) {
      throw InputError(dir_.string() + ": a symbolic link to " +
                       fs::read_symlink(parent / name, ec).string() +
                       ", which is not an existing folder: give the folder itself");
    }
    if (target.filename().empty()) {
      throw InputError(dir_.string() +
                       ": a symbolic link to the root folder: choose a folder "
                       "inside it");
    }
    dir_ = target;
    parent = target.parent_path();
    name = target.filename().string();
  }
  target_ = parent / name;
  // The non-throwing calls throughout: a name the system refuses (too long) is an error message.
  const fs::file_status status = fs::status(target_, ec);
  if (ec && status.type() != fs::file_type::not_found) {
    throw InputError(dir_.string() + ": cannot create output directory (" + ec.message() + ")");
  }
  if (fs::exists(status) && !fs::is_directory(status)) {
    throw InputError(dir_.string() +
                     ": cannot create output directory (a file of that name "
                     "exists)");
  }
  lock_ = parent / ("." + name + ".lock");
  lock_fd_ = LockFile(lock_, dir_);
  if (lock_fd_ < 0) {
    throw InputError(dir_.string() + ": another workcell run is writing to this folder (lock " +
                     lock_.string() + " held): wait for it or choose another output folder");
  }
  if (fs::is_directory(target_, ec) && !OnlyOurFiles(target_)) {
    Unlock();
    throw InputError(dir_.string() +
                     ": holds files workcell did not write there; outputs "
                     "replace their folder whole, so choose a new or empty output folder");
  }
  RemoveStaleStaging(parent, name);
  staging_ = parent / ("." + name + ".staging-" + std::to_string(::getpid()));
  fs::create_directories(staging_, ec);
  if (!ec) {
    try {
      WriteTextFile(staging_ / kStagingMarker, "");
    } catch (const InputError&) {
      ec = std::make_error_code(std::errc::io_error);
    }
  }
  if (ec) {
    const std::string reason = ec.message();  // before the clean-up sets ec again
    std::error_code ignored;
    RemoveSetFolder(staging_, ignored);
    staging_.clear();
    Unlock();
    throw InputError(dir_.string() + ": cannot create output directory (" + reason + ")");
  }
}

OutputSet::~OutputSet() {
  std::error_code ec;
  if (!staging_.empty() && fs::exists(staging_, ec)) RemoveSetFolder(staging_, ec);
  Unlock();
}

void OutputSet::Unlock() {
  if (lock_fd_ < 0) return;
  // Removed while held: a run that opened it meanwhile finds it gone and takes the lock anew.
  ::unlink(lock_.c_str());
  ::close(lock_fd_);
  lock_fd_ = -1;
}

fs::path OutputSet::Stage(const std::string& name) {
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) names_.push_back(name);
  return staging_ / name;
}

fs::path OutputSet::Path(const std::string& name) {
  // The files asked for before this one are written by now.
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) {
    KillHookAfterFiles(names_.size());
  }
  return Stage(name);
}

void OutputSet::Write(const std::string& name, const std::string& text) {
  if (std::find(names_.begin(), names_.end(), name) == names_.end()) {
    KillHookAfterFiles(names_.size());
  }
  WriteTextFile(Stage(name), text);
  KillHookAfterFiles(names_.size());
}

std::string OutputSet::Listing() const {
  std::string text;
  for (std::size_t k = 0; k < names_.size(); ++k) {
    text += k == 0 ? (dir_ / names_[k]).string()
                   : (k + 1 == names_.size() ? " and " : ", ") + names_[k];
  }
  return text;
}

void OutputSet::Commit() {
  KillHookAfterFiles(names_.size());  // the last file was a Path() one
  std::string manifest;
  for (const std::string& name : names_) manifest += name + "\n";
  WriteTextFile(staging_ / kManifest, manifest);
  std::error_code removed;
  fs::remove(staging_ / kStagingMarker, removed);  // the manifest marks the set from here on
  if (const char* hook = std::getenv("WORKCELL_TEST_KILL_BEFORE_COMMIT")) {
    if (*hook != '\0') ::raise(SIGKILL);  // tests: a kill with the new set staged, not in place
  }
  std::error_code ec;
  if (fs::exists(target_, ec)) {
    // One atomic swap: the folder holds the old set or the new one, never a mix.
    if (::renameat2(AT_FDCWD, staging_.c_str(), AT_FDCWD, target_.c_str(), RENAME_EXCHANGE) != 0) {
      throw InputError(dir_.string() + ": cannot put the outputs in place (" +
                       std::strerror(errno) + "); the previous outputs are untouched");
    }
  } else {
    fs::rename(staging_, target_, ec);
    if (ec) {
      throw InputError(dir_.string() + ": cannot put the outputs in place (" + ec.message() + ")");
    }
  }
  committed_ = true;
  RemoveSetFolder(staging_, ec);  // after the swap: the previous set
}

}  // namespace workcell::io
