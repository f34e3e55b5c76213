#include "app/main_window.h"

#include <QApplication>
#include <QCloseEvent>
#include <QDesktopServices>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileDialog>
#include <QFileInfo>
#include <QHeaderView>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QScreen>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTableWidget>
#include <QTimer>
#include <QUndoStack>
#include <QUrl>
#include <QVBoxLayout>
#include <algorithm>

#include "app/arena_panel.h"
#include "app/controller_panel.h"
#include "app/crash_recovery.h"
#include "app/design_panel.h"
#include "app/protocol_panel.h"
#include "app/seed_test_result.h"
#include "app/session_panel.h"
#include "experiments/records/session_record.h"
#include "app/task_panel.h"
#include "app/test_panel.h"
#include "app/live_link.h"
#include "core/modules/module_registry.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_file.h"
#include "views/arena_view.h"
#include "views/robot_inspector.h"

namespace automode::studio {

namespace {
// "controller:", the text form of a U-Human design (simulation/design.h)
QString controllerPrefix() { return QString::fromUtf8(kControllerPrefix.data(), kControllerPrefix.size()); }
}  // namespace

QStringList state_labels(const Design& design) {
  QStringList labels;
  if (design.kind == Design::Kind::External) return {QObject::tr("controller")};
  if (design.kind != Design::Kind::Fsm) return {QObject::tr("network")};
  for (size_t i = 0; i < design.fsm.states.size(); ++i) {
    const ModuleSpec* b = find_behaviour(design.fsm.states[i].behaviour);
    labels << QStringLiteral("S%1 %2").arg(i).arg(b ? QString::fromUtf8(b->name.data(), b->name.size()) : "?");
  }
  return labels;
}

MainWindow::MainWindow(QWidget* parent, const QString& autosave_root)
    : QMainWindow(parent), autosaver_(std::make_unique<Autosaver>(autosave_root)) {
  prompt_ = [this](const QString& action, const QString& what) { return ask_unsaved_changes(this, action, what); };
  recovery_question_ = [this](const QString& title, const QString& text) {
    return QMessageBox::question(this, title, text, QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) ==
           QMessageBox::Yes;
  };
  // 1400×900, or the screen's available area on a smaller (laptop) screen
  const QRect avail = screen() ? screen()->availableGeometry() : QRect(0, 0, 1400, 900);
  resize(std::min(1400, avail.width()), std::min(900, avail.height()));
  editor_ = new views::FsmEditor;
  arena_ = new ArenaPanel;
  split_ = new QSplitter(Qt::Horizontal);
  split_->setObjectName("editorArenaSplit");
  split_->addWidget(editor_);
  split_->addWidget(arena_);
  split_->setStretchFactor(0, 1);
  split_->setStretchFactor(1, 1);
  split_->setChildrenCollapsible(false);
  setCentralWidget(split_);
  buildDocks();
  // the live link: the swarm's states on the graph, the robot clicked in the arena in the Robot dock
  live_ = new LiveLink(this);
  live_->attach(arena_, editor_->canvas(), robot_);
  connect(arena_->view(), &views::ArenaView::robotSelected, this, [this](int robot) {
    if (robot >= 0) findChild<QDockWidget*>("robotDock")->raise();
  });

  connect(tasks_, &TaskPanel::taskChanged, this, [this](std::shared_ptr<const World> world) {
    arena_->setWorld(world);
    tests_->setWorld(world);
    designs_->setTask(tasks_->taskId(), tasks_->taskText());
    sessions_->setTaskId(tasks_->taskId());
    sessions_->setTaskText(tasks_->taskText());
    statusBar()->showMessage(tr("Task %1 loaded").arg(tasks_->taskId()), 5000);
  });
  // a user's change of task asks first when the design has unsaved edits
  tasks_->setChangeGuard([this](const QString& to) { return confirmDiscard(tr("Switch to task %1").arg(to)); });
  connect(editor_, &views::FsmEditor::designChanged, this, &MainWindow::onDesignText);
  connect(editor_, &views::FsmEditor::designChanged, sessions_, &SessionPanel::recordEdit);
  // every edit is an undo command (merged slider moves included); the stack's index moves after
  // the document changed, when isModified() already tells the truth
  connect(editor_->document()->undoStack(), &QUndoStack::indexChanged, this, &MainWindow::onDocumentChanged);
  connect(editor_->document()->undoStack(), &QUndoStack::cleanChanged, this, [this](bool clean) {
    if (clean) autosaver_->clear();  // the file on disk holds the design
    updateTitle();
  });
  connect(editor_, &views::FsmEditor::currentFileChanged, this, [this](const QString& path) {
    tests_->setDesignName(QFileInfo(path).fileName());
    updateTitle();
  });
  connect(protocol_, &ProtocolPanel::studyEnded, this, [this](bool complete) {
    statusBar()->showMessage(complete ? tr("Study complete and analysed") : tr("Study stopped: resumable"), 10000);
  });
  connect(tests_, &TestPanel::replayRequested, arena_, &ArenaPanel::replaySeed);
  connect(tests_, &TestPanel::testFinished, sessions_, &SessionPanel::recordTest);
  // a running C-Human session fixes its task, and a crash leaves it to be resumed
  connect(sessions_, &SessionPanel::stateChanged, this, [this](SessionPanel::State state) {
    tasks_->setLocked(state == SessionPanel::State::Running
                          ? tr("the running C-Human session is on %1: submit it to change the task").arg(tasks_->taskId())
                          : QString());
    if (state != SessionPanel::State::Running) autosaver_->setSessionRecord({});
  });
  connect(sessions_, &SessionPanel::sessionStarted, this, [this](const QString& path) {
    autosaver_->setSessionRecord(QFileInfo(path).absoluteFilePath());
  });
  // a C-Human session started from a study's roles: its task, its designer, its budget
  connect(protocol_, &ProtocolPanel::cHumanSessionRequested, this,
          [this](const QString& task, const QString& designer, double budget_s) {
            if (!loadTask(task)) return;
            sessions_->setDesigner(designer);
            sessions_->setBudgetSeconds(budget_s);
            findChild<QDockWidget*>("sessionDock")->raise();
          });
  connect(designs_, &DesignPanel::designLoaded, this, [this](const QString& text) {
    // an FSM replaces the editor's design; a network or a library only goes to the arena
    const auto design = parse_design(text.trimmed().toStdString());
    const bool replaces_editor = design && design->kind == Design::Kind::Fsm;
    if (!replaces_editor || confirmDiscard(tr("Load the designed FSM"))) loadDesign(text);
  });
  // the U-Human loop: a rebuilt controller is loaded and played at once
  connect(controllers_, &ControllerPanel::designRequested, this, [this](const QString& text) {
    findChild<QDockWidget*>("controllerDock")->raise();
    if (loadDesign(text)) arena_->playback()->play();
  });
  connect(arena_, &ArenaPanel::runFailed, this, [this](const QString& message) {
    statusBar()->showMessage(tr("Run stopped: %1").arg(message));
    if (current_design_.startsWith(controllerPrefix()))
      controllers_->recordFailure(message);
  });
  connect(arena_, &ArenaPanel::runFinished, this, [this](quint64 seed, double score) {
    statusBar()->showMessage(tr("Run on seed %1 finished: F = %2").arg(seed).arg(score, 0, 'g', 6));
    if (current_design_.startsWith(controllerPrefix())) {
      controllers_->recordRun(seed, score);
      return;  // a U-Human run is not a C-Human session's test
    }
    // a run watched to its end is a test of one seed for the session record
    SeedTestResult played;
    played.design = current_design_;
    played.task_id = tasks_->taskId();
    played.seeds = {seed};
    played.scores = {score};
    played.mean = played.median = score;
    sessions_->recordTest(played);
  });
  connect(editor_, &views::FsmEditor::recentFilesChanged, this, &MainWindow::updateRecentMenu);
  buildMenus();
  default_state_ = saveState(kLayoutVersion);
  // the default sizes need the window's size: once it is shown, unless a saved layout came back
  QTimer::singleShot(0, this, [this] {
    if (!layout_restored_) applyDefaultSizes();
  });
  updateTitle();
}

MainWindow::~MainWindow() {
  // the children die after this object's members (the undo stack's clear() alone emits twice):
  // none of their signals may reach this window's slots then
  for (QObject* child : findChildren<QObject*>()) QObject::disconnect(child, nullptr, this, nullptr);
}

void MainWindow::buildDocks() {
  tasks_ = new TaskPanel;
  tests_ = new TestPanel;
  designs_ = new DesignPanel;
  sessions_ = new SessionPanel;
  protocol_ = new ProtocolPanel;
  controllers_ = new ControllerPanel;
  // object names are what saveState() stores: stable, untranslated
  auto dock = [this](QWidget* w, const QString& title, const char* name, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(name);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  dock(tasks_, tr("Task"), "taskDock", Qt::LeftDockWidgetArea);
  QDockWidget* test_dock = dock(tests_, tr("Test"), "testDock", Qt::BottomDockWidgetArea);
  QDockWidget* design_dock = dock(designs_, tr("Automatic design"), "designDock", Qt::BottomDockWidgetArea);
  QDockWidget* session_dock = dock(sessions_, tr("C-Human session"), "sessionDock", Qt::BottomDockWidgetArea);
  QDockWidget* protocol_dock = dock(protocol_, tr("Protocol"), "protocolDock", Qt::BottomDockWidgetArea);
  QDockWidget* controller_dock = dock(controllers_, tr("Controller"), "controllerDock", Qt::BottomDockWidgetArea);
  tabifyDockWidget(test_dock, design_dock);
  tabifyDockWidget(design_dock, session_dock);
  tabifyDockWidget(session_dock, protocol_dock);
  tabifyDockWidget(protocol_dock, controller_dock);
  robot_ = new views::RobotInspector;  // raised when a robot is clicked in the arena
  tabifyDockWidget(controller_dock, dock(robot_, tr("Robot"), "robotDock", Qt::BottomDockWidgetArea));
  test_dock->raise();
}

QList<QAction*> MainWindow::dockToggles() const {
  QList<QAction*> toggles;
  for (QDockWidget* d : findChildren<QDockWidget*>()) toggles << d->toggleViewAction();
  return toggles;
}

QString MainWindow::currentFile() const { return editor_->currentFile(); }

void MainWindow::markDesignUnmodified() { editor_->document()->undoStack()->setClean(); }

bool MainWindow::loadTask(const QString& name_or_file, QString* error) {
  QString message;
  if (tasks_->selectTask(name_or_file, &message)) return true;
  statusBar()->showMessage(message);
  if (error) *error = message;
  return false;
}

bool MainWindow::loadDesign(const QString& text, QString* error) {
  QString message;
  const QString trimmed = text.trimmed();
  if (trimmed.startsWith(QString::fromUtf8(kWeightsPrefix.data(), kWeightsPrefix.size())) ||
      trimmed.startsWith(controllerPrefix())) {
    // a network or a controller library is not editable as a graph: it goes to the arena and the tests only
    auto design = parse_design(text.trimmed().toStdString());
    if (design) {
      onDesignText(text.trimmed());
      return true;
    }
    message = QString::fromStdString(design.error().message);
  } else if (editor_->importString(text, &message)) {
    return true;  // designChanged follows
  }
  statusBar()->showMessage(message);
  if (error) *error = message;
  return false;
}

bool MainWindow::loadController(const QString& path, QString* error) {
  controllers_->setProject(path);
  findChild<QDockWidget*>("controllerDock")->raise();
  if (!controllers_->library().isEmpty()) {
    if (!loadDesign(controllerPrefix() + controllers_->library(), error))
      return false;
    arena_->playback()->play();  // build, run, show: the library is there, so show it
    return true;
  }
  if (controllers_->build()) return true;  // plays once built
  const QString message = controllers_->log().isEmpty() ? tr("%1: nothing to build").arg(path) : controllers_->log().last().section("  ", 1);
  if (error) *error = message;
  return false;
}

void MainWindow::onDesignText(const QString& text) {
  auto design = parse_design(text.toStdString());
  if (!design) {
    statusBar()->showMessage(QString::fromStdString(design.error().message));
    return;
  }
  current_design_ = text;
  auto shared = std::make_shared<const Design>(std::move(*design));
  live_->setDesign(*shared, state_labels(*shared));  // first: the arena's reload shows tick 0
  arena_->setDesign(shared, state_labels(*shared));
  tests_->setDesignName(QFileInfo(editor_->currentFile()).fileName());  // results are labelled with it
  tests_->setDesign(text);
  sessions_->setCurrentDesign(text);
}

}  // namespace automode::studio
