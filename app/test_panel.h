#pragma once
/// Tests the current design on N seeds of the task: per-seed scores in a table, mean, median and
/// a boxplot. Every result is labelled with the design it belongs to (name or text), its task and
/// seeds, and marked stale once the editor's design or the task differs. The History tab keeps
/// every test of the window; up to six ticked ones are drawn side by side as notched boxplots with
/// their scores as points. Double-clicking a seed's row asks for its replay in the arena.
#include <QWidget>
#include <memory>
#include <optional>

#include "app/seed_test_result.h"
#include "app/test_history.h"
#include "simulation/world.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QTabWidget;

namespace automode::views {
class ScoreBoxplot;
}

namespace automode::studio {

class SeedTestRunner;

class TestPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TestPanel(QWidget* parent = nullptr);
  ~TestPanel() override;

  /// the task to test on; results of another task stay in the history, marked stale
  void setWorld(std::shared_ptr<const World> world);
  /// the design to test (canonical FSM string or "weights:" + 50 numbers)
  void setDesign(const QString& text);
  QString design() const { return design_; }
  /// what the user calls the design (its file name; empty: unnamed), for the labels of new tests
  void setDesignName(const QString& name);

  void setSeedCount(int count);
  void setFirstSeed(quint64 seed);
  void setJobs(int jobs);
  bool running() const;
  /// the last finished test, if any
  const std::optional<SeedTestResult>& lastResult() const { return last_; }
  /// true when the shown result is not of the current design on the current task
  bool shownResultStale() const;
  const TestHistory& history() const { return history_; }
  /// ticks (or unticks) a history entry for the comparison; false when six are ticked already
  bool setCompared(size_t index, bool compared);
  /// shows a history entry's scores in the Seeds tab
  void showHistoryEntry(size_t index);

 public slots:
  /// the Run button: false, with the reason shown, when the test cannot start
  bool run();
  void cancel();

 signals:
  void replayRequested(quint64 seed);
  void testFinished(const automode::studio::SeedTestResult& result);

 private:
  void showResult(const SeedTestResult& r, int number);
  void updateStale();
  void updateButtons();
  void refreshHistory();
  void refreshComparison();
  bool isStale(const SeedTestResult& r, QString* why = nullptr) const;

  SeedTestRunner* runner_;
  std::shared_ptr<const World> world_;
  QString design_, design_name_;
  std::optional<SeedTestResult> last_;
  std::optional<SeedTestResult> shown_;  ///< the result in the Seeds tab (the last, or a history entry)
  TestHistory history_;
  bool filling_history_ = false;

  QSpinBox* count_;
  QSpinBox* first_;
  QSpinBox* jobs_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QLabel* title_;
  QLabel* stale_;
  QTabWidget* tabs_;
  QTableWidget* table_;
  QTableWidget* history_table_;
  QLabel* mean_;
  QLabel* median_;
  views::ScoreBoxplot* boxplot_;
};

}  // namespace automode::studio
