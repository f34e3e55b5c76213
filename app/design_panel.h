#pragma once
/// Automatic design from the studio: method, budget, seed, threads and output directory (the
/// budget never below the method's minimum); Start, Cancel and Resume; live simulations done /
/// budget, rate, ETA, iteration, alive candidates and the best so far; the convergence (best
/// estimated F against simulations used, each iteration's elites) drawn as the design runs, from
/// its directory; "Load current best" hands the best candidate so far to the editor at any moment,
/// "Load result" the finished design. At the end the bar shows the simulations used, and why.
#include <QDateTime>
#include <QWidget>
#include <functional>

#include "app/design_trace.h"
#include "app/rate_estimator.h"
#include "experiments/design/design_job.h"
#include "tasks/objectives/objective.h"

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTimer;

namespace automode::views {
class ConvergencePlot;
}

namespace automode::studio {

class DesignRunner;

class DesignPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DesignPanel(QWidget* parent = nullptr);
  ~DesignPanel() override;

  /// the task new designs run on: its id (or file) and its JSON, stored in settings.json
  void setTask(const QString& task_id, const QString& task_json);
  void setMethod(const QString& method);  ///< vanilla, chocolate or evostick
  void setBudget(long budget);
  void setSeed(quint64 seed);
  void setJobs(int jobs);
  void setOutputDirectory(const QString& dir);
  QString outputDirectory() const;
  /// seconds on a monotonic scale for the rate and ETA (tests inject one); default steady_clock
  void setClock(std::function<double()> clock) { clock_ = std::move(clock); }

  DesignRunner& runner() { return *runner_; }
  bool running() const;
  /// the last finished design's text (empty if none)
  QString resultDesign() const { return result_; }
  /// the best candidate so far of the running (or last) design, read from its directory
  QString currentBest() const;
  /// the design directory's convergence as plotted
  const DesignTrace& trace() const { return trace_; }

  /// runs/<method>-<task>-<yyyyMMdd-HHmmss>
  static QString defaultOutputDirectory(const QString& method, const QString& task_id, const QDateTime& when);

 public slots:
  /// Start: false, with the reason shown, when refused (budget below the minimum, directory exists…)
  bool start();
  /// Resume of an interrupted (or finished) design directory
  bool resumeDirectory(const QString& dir);
  void cancel();
  /// emits designLoaded with the last finished design
  void loadResult();
  /// emits designLoaded with the best design so far, while the design runs or after it
  void loadCurrentBest();
  /// re-reads the design directory's log and ledger and redraws the convergence
  void refreshTrace();

 signals:
  void designLoaded(const QString& design_text);
  /// a design finished: its text, mean score over its instances and directory
  void designFinished(const QString& design_text, double mean_score, const QString& dir);

 private:
  void onProgress(const DesignProgress& p);
  void onFinished(const QString& text, double cost, const QString& dir);
  void began();
  void updateButtons();
  void refreshDefaultDirectory();
  void applyMinimumBudget();
  void chooseDirectory();
  void chooseResume();
  double now() const;
  Direction taskDirection() const;  ///< of the running (or last) job's task
  void ended();                     ///< reads the rest of the trace once the design stopped

  DesignRunner* runner_;
  std::function<double()> clock_;
  RateEstimator rate_;
  QString task_id_, task_json_, result_;
  bool dir_edited_ = false;

  QComboBox* method_;
  QSpinBox* budget_;
  QLabel* budget_min_;
  QSpinBox* seed_;
  QSpinBox* jobs_;
  QLineEdit* dir_;
  QPushButton* choose_;
  QPushButton* start_;
  QPushButton* cancel_;
  QPushButton* resume_;
  QPushButton* load_;
  QProgressBar* progress_;
  QLabel* runs_;
  QLabel* rate_label_;
  QLabel* eta_;
  QLabel* iteration_;
  QLabel* alive_;
  QLabel* best_;
  QLabel* status_;
  QLabel* current_best_;
  QPushButton* load_best_;
  views::ConvergencePlot* convergence_;
  QTimer* trace_timer_;
  DesignTrace trace_;
};

}  // namespace automode::studio
