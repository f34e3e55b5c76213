#include "app/main_window.h"

#include <QApplication>
#include <QDockWidget>
#include <QFileDialog>
#include <QInputDialog>
#include <QMenuBar>
#include <QMessageBox>
#include <QSplitter>
#include <QStatusBar>
#include <QTimer>

#include "app/arena_panel.h"
#include "app/controller_panel.h"
#include "app/design_panel.h"
#include "app/protocol_panel.h"
#include "app/seed_test_result.h"
#include "app/session_panel.h"
#include "app/task_panel.h"
#include "app/test_panel.h"
#include "core/modules/module_registry.h"
#include "views/fsm_editor.h"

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

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
  setWindowTitle(tr("AutoMoDe Studio"));
  resize(1400, 900);
  editor_ = new views::FsmEditor;
  arena_ = new ArenaPanel;
  auto* split = new QSplitter(Qt::Horizontal);
  split->addWidget(editor_);
  split->addWidget(arena_);
  split->setStretchFactor(0, 1);
  split->setStretchFactor(1, 1);
  split->setSizes({560, 560});
  setCentralWidget(split);

  tasks_ = new TaskPanel;
  tests_ = new TestPanel;
  designs_ = new DesignPanel;
  sessions_ = new SessionPanel;
  protocol_ = new ProtocolPanel;
  controllers_ = new ControllerPanel;
  auto dock = [this](QWidget* w, const QString& title, Qt::DockWidgetArea area) {
    auto* d = new QDockWidget(title, this);
    d->setObjectName(title);
    d->setWidget(w);
    addDockWidget(area, d);
    return d;
  };
  dock(tasks_, tr("Task"), Qt::LeftDockWidgetArea);
  QDockWidget* test_dock = dock(tests_, tr("Test"), Qt::BottomDockWidgetArea);
  QDockWidget* design_dock = dock(designs_, tr("Automatic design"), Qt::BottomDockWidgetArea);
  QDockWidget* session_dock = dock(sessions_, tr("C-Human session"), Qt::BottomDockWidgetArea);
  tabifyDockWidget(test_dock, design_dock);
  QDockWidget* protocol_dock = dock(protocol_, tr("Protocol"), Qt::BottomDockWidgetArea);
  tabifyDockWidget(design_dock, session_dock);
  tabifyDockWidget(session_dock, protocol_dock);
  QDockWidget* controller_dock = dock(controllers_, tr("Controller"), Qt::BottomDockWidgetArea);
  tabifyDockWidget(protocol_dock, controller_dock);
  test_dock->raise();
  // the editor and the arena get the room, the docks a strip each (once the window has its size)
  QTimer::singleShot(0, this, [this, test_dock] {
    resizeDocks({findChild<QDockWidget*>(tr("Task"))}, {280}, Qt::Horizontal);
    resizeDocks({test_dock}, {230}, Qt::Vertical);
  });

  connect(tasks_, &TaskPanel::taskChanged, this, [this](std::shared_ptr<const World> world) {
    arena_->setWorld(world);
    tests_->setWorld(world);
    designs_->setTask(tasks_->taskId(), tasks_->taskText());
    sessions_->setTaskId(tasks_->taskId());
    sessions_->setTaskText(tasks_->taskText());
    statusBar()->showMessage(tr("Task %1 loaded").arg(tasks_->taskId()), 5000);
  });
  connect(editor_, &views::FsmEditor::designChanged, this, &MainWindow::onDesignText);
  connect(editor_, &views::FsmEditor::designChanged, sessions_, &SessionPanel::recordEdit);
  connect(tests_, &TestPanel::replayRequested, arena_, &ArenaPanel::replaySeed);
  connect(tests_, &TestPanel::testFinished, sessions_, &SessionPanel::recordTest);
  // a C-Human session started from a study's roles: its task, its designer, its budget
  connect(protocol_, &ProtocolPanel::cHumanSessionRequested, this,
          [this, session_dock](const QString& task, const QString& designer, double budget_s) {
            if (!loadTask(task)) return;
            sessions_->setDesigner(designer);
            sessions_->setBudgetSeconds(budget_s);
            session_dock->raise();
          });
  connect(designs_, &DesignPanel::designLoaded, this, [this](const QString& text) { loadDesign(text); });
  // the U-Human loop: a rebuilt controller is loaded and played at once
  connect(controllers_, &ControllerPanel::designRequested, this, [this, controller_dock](const QString& text) {
    controller_dock->raise();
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
}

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
  findChild<QDockWidget*>(tr("Controller"))->raise();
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
  arena_->setDesign(shared, state_labels(*shared));
  tests_->setDesign(text);
  sessions_->setCurrentDesign(text);
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&Open FSM…"), QKeySequence::Open, this, &MainWindow::openFsm);
  file->addAction(tr("&Save FSM"), QKeySequence::Save, this, [this] { saveFsm(false); });
  file->addAction(tr("Save FSM &As…"), QKeySequence::SaveAs, this, [this] { saveFsm(true); });
  recent_ = file->addMenu(tr("Recent files"));
  updateRecentMenu();
  file->addAction(tr("&Import string…"), this, [this] {
    bool ok = false;
    const QString text = QInputDialog::getMultiLineText(this, tr("Import an FSM string"),
                                                        tr("AutoMoDe string or the paper's named dialect:"), {}, &ok);
    if (ok) loadDesign(text);
  });
  file->addAction(tr("Export graph as SVG…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export SVG"), {}, tr("SVG (*.svg)"));
    QString error;
    if (!path.isEmpty() && !editor_->exportSvg(path, &error)) QMessageBox::warning(this, tr("Export"), error);
  });
  file->addAction(tr("Export graph as PNG…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export PNG"), {}, tr("PNG (*.png)"));
    QString error;
    if (!path.isEmpty() && !editor_->exportPng(path, &error)) QMessageBox::warning(this, tr("Export"), error);
  });
  file->addSeparator();
  file->addAction(tr("&Quit"), QKeySequence::Quit, qApp, &QApplication::closeAllWindows);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(editor_->undoAction());
  edit->addAction(editor_->redoAction());
  edit->addAction(editor_->deleteAction());
  edit->addAction(editor_->autoLayoutAction());

  QMenu* run = menuBar()->addMenu(tr("&Run"));
  run->addAction(tr("Play / pause"), this, [this] {
    if (arena_->playback()->playing()) arena_->playback()->pause(); else arena_->playback()->play();
  });
  run->addAction(tr("Step"), arena_->playback(), &PlaybackController::stepOnce);
  run->addAction(tr("Reset"), arena_->playback(), &PlaybackController::reset);
}

void MainWindow::updateRecentMenu() {
  recent_->clear();
  for (const QString& path : editor_->recentFiles()) {
    recent_->addAction(path, this, [this, path] {
      QString error;
      if (editor_->openFile(path, &error)) fsm_path_ = path;
      else statusBar()->showMessage(error);
    });
  }
  recent_->setEnabled(!recent_->isEmpty());
}

void MainWindow::openFsm() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open FSM"), {}, tr("FSM files (*.fsm *.txt)"));
  if (path.isEmpty()) return;
  QString error;
  if (!editor_->openFile(path, &error)) {
    QMessageBox::warning(this, tr("Open FSM"), error);
    return;
  }
  fsm_path_ = path;
  updateRecentMenu();
}

void MainWindow::saveFsm(bool choose_path) {
  QString path = fsm_path_;
  if (choose_path || path.isEmpty())
    path = QFileDialog::getSaveFileName(this, tr("Save FSM"), {}, tr("FSM files (*.fsm)"));
  if (path.isEmpty()) return;
  QString error;
  if (!editor_->saveFile(path, &error)) {
    QMessageBox::warning(this, tr("Save FSM"), error);
    return;
  }
  fsm_path_ = path;
  updateRecentMenu();
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
}

}  // namespace automode::studio
