#pragma once

#include <cstdint>
#include <string>

#include "workcell/hpa/hpa.h"

namespace workcell::cli {

/// A progress bar on stderr: redrawn in place on a terminal, a line per quarter otherwise.
/// It counts what the user asked for: "HPA sampling pass 1/2 [####....] 50% (1000000/2000000
/// samples)", one bar a pass, never the passes' sum.
class ProgressBar {
 public:
  /// `label` ("placement search"), `unit` of the counts ("samples", "evaluations").
  ProgressBar(std::string label, std::string unit, bool enabled);

  /// `done` of `total` in the current stage; a `stage` ("pass 1/2") other than the last one's
  /// starts a new bar.
  void operator()(std::int64_t done, std::int64_t total, const std::string& stage = "");

  /// Ends the bar with the count reached, which may be short of the total (a search that
  /// converged before its budget): "placement search: done, 1095 evaluations (at most 4096)".
  void Finish(std::int64_t done, std::int64_t total);

 private:
  std::string label_;
  std::string unit_;
  bool enabled_;
  bool tty_;
  std::string stage_;
  bool open_ = false;  // a terminal line drawn without its newline
  int last_quarter_ = -1;
};

/// hpa::ComputeHpa's progress (samples done over all passes, of passes x `samples`) as one bar
/// a pass: `samples` is what the user asked for.
hpa::ProgressCallback SamplingProgress(ProgressBar* bar, std::int64_t samples);

}  // namespace workcell::cli
