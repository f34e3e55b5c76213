#pragma once
/// A design's convergence read from its directory as the design writes it: log.jsonl (race steps,
/// race ends, generations) and evaluations.csv (every run's candidate, cost and design). Each
/// update() reads only what was appended since the last one; a log rewritten from the start (a
/// resumed design regenerates it) is read again from the start. Works the same for a running,
/// resumed or finished design directory.
#include <QString>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace automode::studio {

struct ConvergencePoint {
  long runs = 0;        ///< simulations used by the design when the estimate was made
  double cost = 0;      ///< the estimated mean cost (−F for maximised tasks)
  int iteration = 0;    ///< race or generation
  int64_t candidate = 0;
};

class DesignTrace {
 public:
  /// starts over on `dir` (nothing is read until update())
  void setDirectory(const QString& dir);
  QString directory() const { return dir_; }
  /// reads what was appended (at most a few MB of the ledger per call, so the GUI stays live);
  /// true when a point or the current best changed
  bool update();
  /// false while update() has more of the ledger to read
  bool caughtUp() const { return caught_up_; }

  /// the best candidate's estimated cost after each race step or generation
  const std::vector<ConvergencePoint>& best() const { return best_; }
  /// the elites of each finished iteration (race: its elites' mean cost over the race's runs;
  /// EvoStick: the generation's best individual)
  const std::vector<ConvergencePoint>& elites() const { return elites_; }
  /// the current best's design text (canonical FSM or "weights:…"), empty before the first estimate
  std::string currentBest() const;
  int currentIteration() const { return best_.empty() ? 0 : best_.back().iteration; }

 private:
  struct Cost {
    double sum = 0;
    int n = 0;
  };
  void readLedger();
  void readLog();
  void logLine(const std::string& line);

  QString dir_;
  int64_t ledger_at_ = 0, log_at_ = 0;
  std::string ledger_rest_, log_rest_;  ///< a line not yet complete
  bool ledger_header_ = false;
  bool caught_up_ = true;
  std::map<int64_t, std::string> designs_;           ///< candidate → design text
  std::map<std::pair<int, int64_t>, Cost> costs_;   ///< (iteration, candidate) → its runs' costs
  long race_base_ = 0;  ///< runs used by the finished races (Vanilla, Chocolate)
  std::vector<ConvergencePoint> best_, elites_;
};

}  // namespace automode::studio
