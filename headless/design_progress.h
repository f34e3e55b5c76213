#pragma once
/// The live display of a design: simulations done/total, rate, ETA, iteration or generation,
/// candidates alive, best so far; a redrawn line on a terminal, plain lines otherwise.
#include <chrono>
#include <mutex>
#include <string>

#include "experiments/design/design_job.h"
#include "tasks/objectives/objective.h"

namespace automode::cli {

class DesignProgressDisplay {
 public:
  DesignProgressDisplay(std::string label, Direction direction, bool generations);
  /// after every finished run and race step
  void update(const DesignProgress& p);
  void finish();

 private:
  void draw(bool force);
  std::string label_;
  Direction direction_;
  bool generations_;
  bool tty_;
  std::mutex mutex_;
  DesignProgress last_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int last_decile_ = -1;
};

}  // namespace automode::cli
