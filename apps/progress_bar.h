#pragma once

#include <cstdint>
#include <string>

namespace workcell::cli {

/// A progress bar on stderr: redrawn in place on a terminal, a line per quarter otherwise.
class ProgressBar {
 public:
  ProgressBar(std::string label, bool enabled);
  void operator()(std::int64_t done, std::int64_t total);

 private:
  std::string label_;
  bool enabled_;
  bool tty_;
  int last_quarter_ = -1;
};

}  // namespace workcell::cli
