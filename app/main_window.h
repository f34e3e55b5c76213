#pragma once
/// The studio's window: the task panel, the PFSM editor beside the arena view, and docks for
/// testing a design, automatic design and C-Human design sessions. Only wiring lives here.
#include <QMainWindow>
#include <memory>

#include "simulation/design.h"

namespace automode::views {
class FsmEditor;
}

namespace automode::studio {

class ArenaPanel;
class ControllerPanel;
class DesignPanel;
class ProtocolPanel;
class SessionPanel;
class TaskPanel;
class TestPanel;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  explicit MainWindow(QWidget* parent = nullptr);

  /// a task by built-in id or file; false with the message in the status bar
  bool loadTask(const QString& name_or_file, QString* error = nullptr);
  /// a design in text form: an FSM string (either dialect) goes into the editor, "weights:…" and
  /// "controller:…" to the arena
  bool loadDesign(const QString& text, QString* error = nullptr);
  /// a U-Human controller project (built first if it has no library yet) or a .so, in the Controller dock
  bool loadController(const QString& path, QString* error = nullptr);

  views::FsmEditor* editor() { return editor_; }
  ArenaPanel* arena() { return arena_; }
  TaskPanel* tasks() { return tasks_; }
  TestPanel* tests() { return tests_; }
  DesignPanel* designs() { return designs_; }
  SessionPanel* sessions() { return sessions_; }
  ProtocolPanel* protocol() { return protocol_; }
  ControllerPanel* controllers() { return controllers_; }
  /// the design the arena plays and tests run: canonical FSM string or "weights:…"
  QString currentDesign() const { return current_design_; }

 private:
  void buildMenus();
  void onDesignText(const QString& text);
  void updateRecentMenu();
  void openFsm();
  void saveFsm(bool choose_path);

  views::FsmEditor* editor_;
  ArenaPanel* arena_;
  TaskPanel* tasks_;
  TestPanel* tests_;
  DesignPanel* designs_;
  SessionPanel* sessions_;
  ProtocolPanel* protocol_;
  ControllerPanel* controllers_;
  QMenu* recent_ = nullptr;
  QString fsm_path_;
  QString current_design_;
};

/// "S0 attraction"-style labels for the arena legend; one "network" or "controller" row otherwise
QStringList state_labels(const Design& design);

}  // namespace automode::studio
