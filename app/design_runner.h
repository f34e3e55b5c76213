#pragma once
/// Runs an automatic design (DesignJob over threads) on a worker thread so the GUI stays live.
/// Progress, the result, a failure or the cancel arrive as signals on the runner's thread. A
/// cancelled design leaves its directory resumable: resume() finishes it with the design.json an
/// uninterrupted run writes.
#include <QMetaType>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

#include "experiments/design/design_job.h"

namespace automode::studio {

class DesignRunner : public QObject {
  Q_OBJECT
 public:
  explicit DesignRunner(QObject* parent = nullptr);
  /// cancels a running design and waits for the runs in flight
  ~DesignRunner() override;

  /// A new design in `out_dir` (which must not exist) with `jobs` threads (≤ 0: one per core).
  /// False, with lastError(), when a design is running or the settings or directory are refused.
  bool start(const DesignSettings& settings, const QString& out_dir, int jobs = 0);
  /// Finishes the design in `dir`; a finished one reports its design.json at once (finished()).
  bool resume(const QString& dir, int jobs = 0);
  /// Stops before the next chunk of runs (a few per thread); cancelled() follows.
  void cancel();

  /// true from start()/resume() until finished(), failed() or cancelled() has been emitted
  bool running() const { return running_; }
  QString lastError() const { return error_; }
  /// the job's directory and settings (after start() or resume())
  QString dir() const { return dir_; }
  const DesignSettings& settings() const { return settings_; }

 signals:
  /// at most 20 a second; the last state is always reported before the end
  void progress(const automode::DesignProgress& progress);
  /// the best design's text, its mean cost (−F for maximised tasks) and the directory
  void finished(const QString& design_text, double best_mean_cost, const QString& dir);
  void failed(const QString& message);
  void cancelled();

 private:
  bool launch(DesignJob job, int jobs);
  void join();

  std::thread worker_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool running_ = false;
  QString error_;
  QString dir_;
  DesignSettings settings_;
};

/// The best design of a finished job's design.json: its text and mean cost.
Expected<std::pair<std::string, double>> read_design_result(const std::string& design_json_path);

/// What a finished job's design.json says about its budget: simulations used of the budget and the
/// method's stop rule ("survivors", "budget", "iteration budget", "generations", …).
struct DesignBudgetUse {
  long used = 0;
  long budget = 0;
  int iterations = 0;
  std::string stop_reason;
};
Expected<DesignBudgetUse> read_design_budget_use(const std::string& design_json_path);

}  // namespace automode::studio

Q_DECLARE_METATYPE(automode::DesignProgress)
