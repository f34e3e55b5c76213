#pragma once
/// The protocol view: a study file or a study's output directory, its phases (each design, the
/// assessment's runs) with their progress read from the directory as a run writes it, the roles
/// of the paper's Table 2 with a C-Human session started for a role, and the report: analyse the
/// runs and show the plots. Studies run with `automode study run` (long; a terminal or a cluster).
#include <QWidget>
#include <optional>

#include "simulation/study_loader.h"

class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QTableWidget;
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

 private:
  void showStudy();
  void showPlot(const QString& file);
  void requestSession();

  std::optional<LoadedStudy> study_;
  QString dir_;
  int runs_recorded_ = 0;
  int runs_total_ = 0;
  QLabel* title_;
  QLabel* message_;
  QTableWidget* designs_;
  QTableWidget* roles_;
  QProgressBar* assessment_;
  QListWidget* plots_;
  QSvgWidget* plot_view_;
  QPushButton* session_;
  QPushButton* analyze_;
  QTimer* refresh_;
};

}  // namespace automode::studio
