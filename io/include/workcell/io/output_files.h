#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace workcell::io {

/// A command's outputs, written as one set so that a reader of the output folder never sees a
/// mix of two runs, nor a half-written file:
/// - the constructor takes a lock (a hidden `.NAME.lock` file beside the folder, held with
///   flock(2) for the object's life, so a crashed run frees it, and removed by the destructor)
///   and creates a staging folder `.NAME.staging-PID` beside the output folder, marked as the
///   tool's by a `.workcell-staging` file;
/// - files are written into the staging folder (Write, or Path for writers that open files
///   themselves);
/// - Commit() swaps the staging folder with the output folder in one rename(2)
///   (renameat2 RENAME_EXCHANGE when the folder exists), then removes the previous set.
/// A run that ends without Commit() (an error, a kill) leaves the previous set as it was; a kill
/// during Commit() leaves either the whole previous set or the whole new one. The output folder
/// must hold only what workcell wrote there (a `.workcell-set` file lists it), since the swap
/// replaces it whole. The staging folders that killed runs left beside it (marked, or holding a
/// set's manifest) are removed by the next run to the folder, once it holds the lock. A
/// symbolic link given as the folder is followed: the set goes to its target, under the target's
/// lock. The root folder is refused.
/// Tests may kill the process (SIGKILL) at chosen points through two environment variables:
/// WORKCELL_TEST_KILL_AFTER_FILE=K once the set's first K files are written (0: before any),
/// WORKCELL_TEST_KILL_BEFORE_COMMIT=1 with the whole set staged, just before the swap.
class OutputSet {
 public:
  /// @throws InputError naming the folder when it cannot be created or locked (another run
  ///         writing to it: "another workcell run is writing to DIR"), when it exists and
  ///         holds files workcell did not write there, when it is the root folder, or a
  ///         symbolic link to no existing folder.
  explicit OutputSet(const std::string& dir);
  /// Removes the staging folder when Commit() was not reached; the output folder is untouched.
  ~OutputSet();
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;

  /// Where the file `name` of the set is written before Commit().
  std::filesystem::path Path(const std::string& name);
  /// Writes `text` as the set's file `name`. @throws InputError naming the file, with "no space
  /// left on the device holding MOUNT" when the disk is full.
  void Write(const std::string& name, const std::string& text);
  /// Puts the set in place. @throws InputError when the folder cannot be swapped.
  void Commit();

  /// The output folder, as given (a symbolic link's target where the link was given).
  const std::filesystem::path& dir() const { return dir_; }
  /// The set's files in the order they were written: "DIR/check.json, check.svg and
  /// trajectory.csv" (the first with the folder), for a run's last line.
  std::string Listing() const;

 private:
  // Records `name` as one of the set's files; returns its path in the staging folder.
  std::filesystem::path Stage(const std::string& name);
  // Removes the lock file and releases it, when held.
  void Unlock();

  std::filesystem::path dir_, target_, staging_, lock_;  // target_: the real path swapped
  std::vector<std::string> names_;
  int lock_fd_ = -1;
  bool committed_ = false;
};

/// Writes `text` to `path` in one go, syncing it. @throws InputError naming the file when it
/// cannot be written, with "no space left on the device holding MOUNT" when the disk is full.
void WriteTextFile(const std::filesystem::path& path, const std::string& text);

}  // namespace workcell::io
