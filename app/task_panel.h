#pragma once
/// Chooses the task: a built-in one (resources/tasks) or a task file; shows its description,
/// its arena and its objective. Owns the shared, read-only World every run of the studio uses.
#include <QWidget>
#include <memory>

#include "simulation/world.h"

class QComboBox;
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

 signals:
  void taskChanged(std::shared_ptr<const World> world);

 private:
  void openFile();

  QComboBox* choice_;
  QLabel* error_;
  QPlainTextEdit* description_;
  views::ArenaView* preview_;
  std::shared_ptr<const World> world_;
  QString task_text_;
};

}  // namespace automode::studio
