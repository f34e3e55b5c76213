#pragma once
/// Runs one design on N consecutive seeds of a task on a background thread, so the GUI stays
/// responsive; progress and the result arrive as signals on the thread that owns the runner.
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

#include "app/seed_test_result.h"
#include "simulation/world.h"

namespace automode::studio {

class SeedTestRunner : public QObject {
  Q_OBJECT
 public:
  explicit SeedTestRunner(QObject* parent = nullptr);
  /// cancels a running test and waits for the runs in flight (at most one per thread)
  ~SeedTestRunner() override;

  /// Starts the test of `design` (canonical FSM or "weights:" + 50 numbers) on seeds first_seed …
  /// first_seed + count − 1 with `jobs` threads (≤ 0: one per core). False, with lastError(), when a
  /// test is already running, the world is missing, count < 1 or the design does not parse.
  bool start(std::shared_ptr<const World> world, const QString& design, quint64 first_seed, int count, int jobs = 0);
  /// Stops after the runs in flight; finished() then reports the seeds done, with cancelled = true.
  void cancel();
  /// true from start() until finished() has been emitted
  bool running() const { return running_; }
  QString lastError() const { return error_; }

 signals:
  /// runs done so far out of total (throttled; the last one always has done == total unless cancelled)
  void progress(int done, int total);
  void finished(const automode::studio::SeedTestResult& result);

 private:
  void deliver(const SeedTestResult& result);

  std::thread worker_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool running_ = false;
  QString error_;
};

}  // namespace automode::studio
