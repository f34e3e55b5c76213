#pragma once
/// Progress of a long job on stderr: a live bar on a terminal, plain lines otherwise.
#include <chrono>
#include <mutex>
#include <string>

namespace automode::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, int total);
  /// Reports `done` of `total` units finished; thread-safe.
  void update(int done);
  /// Ends the bar line.
  void finish();

 private:
  std::string label_;
  int total_;
  bool tty_;
  int last_line_percent_ = -1;
  std::chrono::steady_clock::time_point start_;
  std::mutex mutex_;
};

}  // namespace automode::cli
