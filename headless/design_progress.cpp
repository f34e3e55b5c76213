#include "headless/design_progress.h"

#include <unistd.h>

#include <cstdio>

namespace automode::cli {

DesignProgressDisplay::DesignProgressDisplay(std::string label, Direction direction, bool generations)
    : label_(std::move(label)),
      direction_(direction),
      generations_(generations),
      tty_(::isatty(STDERR_FILENO)),
      start_(std::chrono::steady_clock::now()),
      last_draw_(start_) {}

void DesignProgressDisplay::update(const DesignProgress& p) {
  std::lock_guard<std::mutex> lock(mutex_);
  last_ = p;
  draw(false);
}

void DesignProgressDisplay::draw(bool force) {
  const auto now = std::chrono::steady_clock::now();
  const long done = std::min(last_.runs_done, last_.budget);
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  // after a resume the replayed runs arrive at once, so the rate starts high and settles
  const double rate = elapsed > 0 ? done / elapsed : 0;
  const double eta = rate > 0 ? (last_.budget - done) / rate : 0;
  const int percent = last_.budget > 0 ? static_cast<int>(done * 100 / last_.budget) : 100;
  char best[64] = "-";
  if (last_.has_best) std::snprintf(best, sizeof best, "%.6g", score_of_cost(last_.best_mean_cost, direction_));
  char line[256];
  std::snprintf(line, sizeof line, "%s %ld/%ld sims (%d%%)  %.1f/s  ETA %.0fs  %s %d  alive %d  best %s", label_.c_str(),
                done, last_.budget, percent, rate, eta, generations_ ? "generation" : "iteration", last_.iteration,
                last_.alive, best);
  if (tty_) {
    if (!force && now - last_draw_ < std::chrono::milliseconds(200)) return;
    std::fprintf(stderr, "\r%-110s", line);
    std::fflush(stderr);
  } else {
    // plain lines: every 10 % of the budget
    if (!force && percent / 10 == last_decile_) return;
    last_decile_ = percent / 10;
    std::fprintf(stderr, "%s\n", line);
  }
  last_draw_ = now;
}

void DesignProgressDisplay::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  draw(true);
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace automode::cli
