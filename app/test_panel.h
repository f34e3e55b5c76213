#pragma once
/// Tests the current design on N seeds of the task: per-seed scores in a table, mean, median and
/// a boxplot. Double-clicking a seed's row asks for its replay in the arena.
#include <QWidget>
#include <memory>
#include <optional>

#include "app/seed_test_result.h"
#include "simulation/world.h"

class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;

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

  /// the task to test on; clears the results of the previous task
  void setWorld(std::shared_ptr<const World> world);
  /// the design to test (canonical FSM string or "weights:" + 50 numbers)
  void setDesign(const QString& text);
  QString design() const { return design_; }

  void setSeedCount(int count);
  void setFirstSeed(quint64 seed);
  void setJobs(int jobs);
  bool running() const;
  /// the last finished test, if any
  const std::optional<SeedTestResult>& lastResult() const { return last_; }

 public slots:
  /// the Run button: false, with the reason shown, when the test cannot start
  bool run();
  void cancel();

 signals:
  void replayRequested(quint64 seed);
  void testFinished(const automode::studio::SeedTestResult& result);

 private:
  void showResult(const SeedTestResult& r);
  void updateButtons();

  SeedTestRunner* runner_;
  std::shared_ptr<const World> world_;
  QString design_;
  std::optional<SeedTestResult> last_;

  QSpinBox* count_;
  QSpinBox* first_;
  QSpinBox* jobs_;
  QPushButton* run_;
  QPushButton* cancel_;
  QProgressBar* progress_;
  QLabel* status_;
  QTableWidget* table_;
  QLabel* mean_;
  QLabel* median_;
  views::ScoreBoxplot* boxplot_;
};

}  // namespace automode::studio
