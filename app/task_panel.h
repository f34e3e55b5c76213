#pragma once
/// Chooses the task: a built-in one (resources/tasks) or a task file; shows its description,
/// its arena and its objective. Owns the shared, read-only World every run of the studio uses.
#include <QWidget>
#include <functional>
#include <memory>

#include "simulation/world.h"

class QComboBox;
class QPushButton;
class QPlainTextEdit;
class QLabel;

namespace automode::views {
class ArenaView;
}

namespace automode::studio {

class TaskPanel : public QWidget {
  Q_OBJECT
 public:
  explicit TaskPanel(QWidget* parent = nullptr);

  /// a built-in id or a task file; false with the reason shown (and returned) when it does not load
  bool selectTask(const QString& name_or_file, QString* error = nullptr);
  std::shared_ptr<const World> world() const { return world_; }
  QString taskId() const;
  /// the task's JSON text, as designs and sessions store it
  QString taskText() const { return task_text_; }
  /// asked before a change the user makes in the panel (the combo, a task file), with the new
  /// task's name; false keeps the current task
  void setChangeGuard(std::function<bool(const QString& to)> guard) { guard_ = std::move(guard); }
  /// a non-empty reason fixes the task (a running C-Human session): the controls are disabled and
  /// selectTask refuses with the reason; empty unlocks
  void setLocked(const QString& reason);
  QString lockReason() const { return lock_reason_; }

 signals:
  void taskChanged(std::shared_ptr<const World> world);

 private:
  void openFile();
  /// a change asked for in the panel: through the guard, then selectTask
  void userSelect(const QString& name_or_file);
  void showError(const QString& message);

  QComboBox* choice_;
  QLabel* error_;
  QPlainTextEdit* description_;
  views::ArenaView* preview_;
  std::shared_ptr<const World> world_;
  QString task_text_;
  QPushButton* open_;
  std::function<bool(const QString&)> guard_;
  QString lock_reason_;
};

}  // namespace automode::studio
