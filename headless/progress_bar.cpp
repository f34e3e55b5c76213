#include "headless/progress_bar.h"

#include <cstdio>
#include <unistd.h>

namespace automode::cli {

ProgressBar::ProgressBar(std::string label, int total)
    : label_(std::move(label)), total_(total), tty_(::isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

void ProgressBar::update(int done) {
  std::lock_guard<std::mutex> lock(mutex_);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (total_ - done) / rate : 0;
  const int percent = total_ > 0 ? done * 100 / total_ : 100;
  if (tty_) {
    constexpr int width = 30;
    const int filled = total_ > 0 ? done * width / total_ : width;
    std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d  %.1f/s  ETA %.0fs ", label_.c_str(), filled,
                 "##############################", width - filled, "", done, total_, rate, eta);
    std::fflush(stderr);
  } else if (percent / 10 != last_line_percent_ / 10 || done == total_) {
    // plain lines every 10 % when not on a terminal
    last_line_percent_ = percent;
    std::fprintf(stderr, "%s: %d/%d (%d%%), %.1f/s, ETA %.0fs\n", label_.c_str(), done, total_, percent, rate, eta);
  }
}

void ProgressBar::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace automode::cli
