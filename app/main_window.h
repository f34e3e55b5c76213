#pragma once
/// The studio's window: the task panel, the PFSM editor beside the arena view, and docks for
/// testing a design, automatic design and C-Human design sessions. Wiring, menus and the
/// never-lose-work rules (prompts, autosave, recovery, the saved layout) live here.
#include <QByteArray>
#include <QList>
#include <QMainWindow>
#include <memory>

#include "app/autosave.h"
#include "app/crash_recovery.h"
#include "app/unsaved_changes.h"
#include "simulation/design.h"

class QSplitter;

namespace automode::views {
class FsmEditor;
class RobotInspector;
}

namespace automode::studio {

class ArenaPanel;
class ControllerPanel;
class DesignPanel;
class ProtocolPanel;
class SessionPanel;
class TaskPanel;
class TestPanel;
class LiveLink;

class MainWindow : public QMainWindow {
  Q_OBJECT
 public:
  /// autosave_root: where the open design is autosaved (default: the application's data folder)
  explicit MainWindow(QWidget* parent = nullptr, const QString& autosave_root = Autosaver::defaultRoot());
  ~MainWindow() override;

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
  /// the swarm's states on the graph and the robot clicked in the arena (the Robot dock)
  LiveLink* liveLink() { return live_; }
  views::RobotInspector* robotInspector() { return robot_; }
  Autosaver* autosaver() { return autosaver_.get(); }
  /// the longest time autosaving held the GUI thread (the JSON text and the hand-over), in µs
  qint64 maxAutosaveMicros() const { return max_autosave_us_; }
  /// the design the arena plays and tests run: canonical FSM string or "weights:…"
  QString currentDesign() const { return current_design_; }
  /// the .fsm file the design was opened from or saved to; empty for a new design
  QString currentFile() const;

  /// the question asked before unsaved work would be lost (tests answer it)
  void setUnsavedPrompt(UnsavedPrompt prompt) { prompt_ = std::move(prompt); }
  /// the design as loaded is the baseline: no prompt, nothing to autosave, until it is edited
  void markDesignUnmodified();

  /// File → New, Open, Save, Save as without dialogs; each asks the unsaved-changes question first
  /// where work would be lost. saveFsmTo adds ".fsm" to a name without a suffix.
  bool newFsm();
  bool openFsmFile(const QString& path, QString* error = nullptr);
  bool saveFsmTo(const QString& path, QString* error = nullptr);
  /// the File dialogs' filters: .fsm first, plain FSM strings, everything
  static QString fsmFileFilter();
  /// "mydesign" → "mydesign.fsm"; a name that has a suffix is kept
  static QString withFsmSuffix(const QString& path);

  /// the dock layout, splitter sizes and geometry of the last session (QSettings); false if none
  bool restoreLayout();
  /// the layout the window was built with, every dock shown
  void resetLayout();
  /// designs and C-Human sessions that a crashed studio left behind, offered back
  /// (app/crash_recovery.h); returns how many were recovered
  int offerRecovery();
  /// the yes/no question offerRecovery asks (tests answer it)
  void setRecoveryQuestion(RecoveryQuestion ask) { recovery_question_ = std::move(ask); }
  /// recovers one autosaved design into the editor (modified, with its original file as the file)
  bool recoverDesign(const Autosaver::Orphan& orphan, QString* error = nullptr);
  /// resumes a C-Human session left running: its task, its last FSM, its clock
  bool resumeSessionRecord(const QString& path, QString* error = nullptr);

  /// every dock's toggle, in the View menu
  QList<QAction*> dockToggles() const;
  /// (name, shortcut) of every action with a shortcut, for Help → Keyboard shortcuts
  QList<QPair<QString, QString>> shortcutList() const;

 protected:
  void closeEvent(QCloseEvent* event) override;

 private:
  void buildDocks();
  void buildMenus();
  void onDesignText(const QString& text);
  void onDocumentChanged();
  void updateTitle();
  void updateRecentMenu();
  void openFsmDialog();
  bool saveFsm(bool choose_path);
  /// false when the user cancelled; true when nothing is lost (saved, discarded, or unmodified)
  bool confirmDiscard(const QString& action);
  /// false when the user cancelled quitting with a running C-Human session
  bool confirmSessionQuit();
  void saveLayout();
  void applyDefaultSizes();
  void showShortcuts();
  void showAbout();

  views::FsmEditor* editor_;
  ArenaPanel* arena_;
  TaskPanel* tasks_;
  TestPanel* tests_;
  DesignPanel* designs_;
  SessionPanel* sessions_;
  ProtocolPanel* protocol_;
  ControllerPanel* controllers_;
  views::RobotInspector* robot_ = nullptr;
  LiveLink* live_ = nullptr;
  QSplitter* split_ = nullptr;
  QMenu* recent_ = nullptr;
  QMenu* view_ = nullptr;
  QString current_design_;
  UnsavedPrompt prompt_;
  RecoveryQuestion recovery_question_;
  std::unique_ptr<Autosaver> autosaver_;
  QByteArray default_state_;  ///< the dock layout as built, for View → Reset layout
  bool layout_restored_ = false;
  static constexpr int kLayoutVersion = 1;  ///< bumped when the docks change, so an old saved layout is ignored
  qint64 max_autosave_us_ = 0;
};

/// "S0 attraction"-style labels for the arena legend; one "network" or "controller" row otherwise
QStringList state_labels(const Design& design);

}  // namespace automode::studio
