#pragma once
/// The protocol view: a study file or a study's output directory, its phases (each design, the
/// assessment's runs) with their progress, the roles of the paper's Table 2 with a C-Human session
/// started for a role, and the report: analyse the runs and show the plots. A study runs from here
/// (Run into the output directory, Resume a directory, Cancel) through the engine of `automode
/// study run` on a background thread, with live progress; a complete study is analysed at once.
/// A study run by the CLI meanwhile is followed by re-reading its directory.
#include <QWidget>
#include <optional>

#include "app/study_job_runner.h"
#include "experiments/study/study_loader.h"

class QLabel;
class QLineEdit;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTabWidget;
class QTimer;
class QSvgWidget;

namespace automode::studio {

class ProtocolPanel : public QWidget {
  Q_OBJECT
 public:
  explicit ProtocolPanel(QWidget* parent = nullptr);

  /// a study file; its output directory (for progress and the report) may follow
  bool openStudy(const QString& path, QString* error = nullptr);
  /// a study's output directory (DIR/study.json)
  bool openDirectory(const QString& dir, QString* error = nullptr);
  /// re-reads the directory: designs done, runs recorded
  void refresh();
  /// analyses DIR/runs.csv into DIR/report and lists the plots
  bool analyze(QString* error = nullptr);

  /// Runs the open study file into `out_dir` (empty: the Output field, by default runs/<study
  /// name>); an output directory that holds this study continues. False, with the reason, when
  /// no study file is open or a study is running.
  bool runStudy(const QString& out_dir = {}, QString* error = nullptr);
  /// continues the open output directory's study
  bool resumeStudy(QString* error = nullptr);
  /// stops after the runs in flight; Resume continues
  void cancelStudy();
  bool studyRunning() const { return runner_->running(); }
  StudyJobRunner& studyRunner() { return *runner_; }
  void setJobs(int jobs);
  /// at most this many assessment runs per session (< 0: all), for a quick look
  void setMaxRuns(long max_runs) { max_runs_ = max_runs; }
  void setOutputDirectory(const QString& dir);

  const std::optional<LoadedStudy>& study() const { return study_; }
  QString directory() const { return dir_; }
  int runsRecorded() const { return runs_recorded_; }
  int runsTotal() const { return runs_total_; }
  QTableWidget* designTable() { return designs_; }
  QTableWidget* roleTable() { return roles_; }
  QListWidget* plotList() { return plots_; }
  QPushButton* sessionButton() { return session_; }

 signals:
  /// a C-Human session for `task` by `designer` (the role chosen in the roles table)
  void cHumanSessionRequested(const QString& task, const QString& designer, double budget_s);
  /// a study run from this view ended: complete (and analysed) or not
  void studyEnded(bool complete);

 private:
  void showStudy();
  void showPlot(const QString& file);
  void requestSession();
  void onStudyProgress(const StudyJobProgress& p);
  void onStudyFinished(const StudyRunSummary& s);
  void studyBegan();
  void updateButtons();

  std::optional<LoadedStudy> study_;
  QString study_file_;  ///< the open study file (empty when a directory is open)
  QString dir_;
  int runs_recorded_ = 0;
  int runs_total_ = 0;
  long max_runs_ = -1;
  StudyJobRunner* runner_;
  QLabel* title_;
  QLabel* message_;
  QTabWidget* tabs_;
  QTableWidget* designs_;
  QTableWidget* roles_;
  QProgressBar* design_progress_;
  QLabel* design_live_;
  QProgressBar* assessment_;
  QListWidget* plots_;
  QSvgWidget* plot_view_;
  QPushButton* session_;
  QPushButton* analyze_;
  QPushButton* run_;
  QPushButton* resume_;
  QPushButton* cancel_;
  QSpinBox* jobs_;
  QLineEdit* output_;
  QTimer* refresh_;
};

}  // namespace automode::studio
