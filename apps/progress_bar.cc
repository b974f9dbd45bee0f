#include "progress_bar.h"

#include <unistd.h>

#include <cstdio>

namespace workcell::cli {

ProgressBar::ProgressBar(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), tty_(isatty(STDERR_FILENO) != 0) {}

void ProgressBar::operator()(std::int64_t done, std::int64_t total) {
  if (!enabled_ || total <= 0) return;
  const int percent = static_cast<int>(100 * done / total);
  if (tty_) {
    const int filled = percent * 40 / 100;
    std::fprintf(stderr, "\r%s [%s%s] %3d%% (%lld/%lld)", label_.c_str(),
                 std::string(filled, '#').c_str(), std::string(40 - filled, '.').c_str(), percent,
                 static_cast<long long>(done), static_cast<long long>(total));
    if (done == total) std::fprintf(stderr, "\n");
  } else if (percent / 25 > last_quarter_) {
    last_quarter_ = percent / 25;
    std::fprintf(stderr, "%s: %d%% (%lld/%lld)\n", label_.c_str(), percent,
                 static_cast<long long>(done), static_cast<long long>(total));
  }
}

}  // namespace workcell::cli
