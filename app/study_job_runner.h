#pragma once
/// Runs a study (experiments/study/study_runner.h, the engine of `automode study run`) on a worker thread
/// so the window stays live: a new study from its file into an output directory, or the resume of
/// an output directory. Progress, the end, a failure arrive as signals on the runner's thread;
/// cancel() stops after the runs in flight and leaves the directory resumable.
#include <QMetaType>
#include <QObject>
#include <QString>
#include <atomic>
#include <memory>
#include <thread>

#include "experiments/study/study_runner.h"

namespace automode::studio {

/// StudyProgress with the design's figures held by value, for a queued signal
struct StudyJobProgress {
  QString phase;  ///< "design" or "assessment"
  int done = 0, total = 0;
  QString what;
  bool has_design = false;
  DesignProgress design;
};

class StudyJobRunner : public QObject {
  Q_OBJECT
 public:
  explicit StudyJobRunner(QObject* parent = nullptr);
  /// cancels a running study and waits for the runs in flight
  ~StudyJobRunner() override;

  /// The study of `study_file` into `out_dir` (new or empty, or holding this same study) with
  /// `jobs` threads (≤ 0: one per core); `max_runs` ≥ 0 stops after that many assessment runs.
  /// False, with lastError(), when one is running; the study's errors arrive by failed().
  bool start(const QString& study_file, const QString& out_dir, int jobs = 0, long max_runs = -1);
  /// continues the study in `dir` from DIR/study.json
  bool resume(const QString& dir, int jobs = 0, long max_runs = -1);
  void cancel();

  bool running() const { return running_; }
  QString lastError() const { return error_; }
  QString dir() const { return dir_; }

 signals:
  /// at most 20 a second; the last state before the end is always reported
  void progress(const automode::studio::StudyJobProgress& progress);
  /// the session ended (complete, stopped by max_runs, or cancelled: summary.cancelled)
  void finished(const automode::StudyRunSummary& summary);
  void failed(const QString& message);

 private:
  bool launch(QString study_file, QString dir, int jobs, long max_runs);

  std::thread worker_;
  std::shared_ptr<std::atomic<bool>> cancel_;
  bool running_ = false;
  QString error_, dir_;
};

}  // namespace automode::studio

Q_DECLARE_METATYPE(automode::studio::StudyJobProgress)
Q_DECLARE_METATYPE(automode::StudyRunSummary)
