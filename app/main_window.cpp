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
#include "app/session_record.h"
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

QSettings studio_settings() { return QSettings("AutoMoDe", "Studio"); }
constexpr char kGeometryKey[] = "window/geometry";
constexpr char kStateKey[] = "window/state";
constexpr char kSplitKey[] = "window/split";
constexpr int kLayoutVersion = 1;  ///< bumped when the docks change, so an old saved layout is ignored

QString docs_dir() { return QStringLiteral(AUTOMODE_DOCS_DIR); }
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

void MainWindow::onDocumentChanged() {
  // every edit, moves included, is autosaved while the design differs from its file
  QElapsedTimer gui_time;  // what autosaving costs the GUI thread: the JSON text and a hand-over
  gui_time.start();
  const views::FsmDocument* doc = editor_->document();
  if (!editor_->isModified() || doc->stateCount() == 0) {
    autosaver_->clear();
  } else {
    autosaver_->save(views::fsm_file_json(doc->fsm(), doc->positions()), editor_->currentFile());
  }
  max_autosave_us_ = std::max(max_autosave_us_, gui_time.nsecsElapsed() / 1000);
  // the writer's last result (the write before this one): a failure is said where the user looks
  const QString failed = autosaver_->lastError();
  if (!failed.isEmpty()) statusBar()->showMessage(tr("Autosave failed: %1").arg(failed));
  updateTitle();
}

void MainWindow::updateTitle() {
  const QString file = editor_->currentFile();
  const QString name = file.isEmpty() ? tr("Untitled") : QFileInfo(file).fileName();
  // [*] is where Qt shows the modified marker
  setWindowTitle(tr("%1[*] — AutoMoDe Studio").arg(name));
  setWindowModified(editor_->isModified());
}

bool MainWindow::confirmDiscard(const QString& action) {
  if (!editor_->isModified() || editor_->document()->stateCount() == 0) return true;
  const QString file = editor_->currentFile();
  const QString what = file.isEmpty() ? tr("The design has not been saved.")
                                      : tr("The design has changes not saved to %1.").arg(QFileInfo(file).fileName());
  switch (prompt_(action, what)) {
    case UnsavedChoice::Save: return saveFsm(false);
    case UnsavedChoice::Discard: return true;
    case UnsavedChoice::Cancel: break;
  }
  return false;
}

bool MainWindow::confirmSessionQuit() {
  if (sessions_->state() != SessionPanel::State::Running) return true;
  // Save = submit the session, Discard = quit and resume it later (its record is on disk)
  switch (prompt_(tr("Quit"), tr("A C-Human session is running (%1 left). Submit it now, or quit and resume it on "
                                 "the next start?").arg(sessions_->countdownText()))) {
    case UnsavedChoice::Save: return sessions_->submit();
    case UnsavedChoice::Discard: return true;
    case UnsavedChoice::Cancel: break;
  }
  return false;
}

void MainWindow::closeEvent(QCloseEvent* event) {
  if (!confirmDiscard(tr("Quit")) || !confirmSessionQuit()) {
    event->ignore();
    return;
  }
  saveLayout();
  autosaver_->clear();  // the design was saved or deliberately discarded
  // a session left running is offered for resumption on the next start
  if (sessions_->state() == SessionPanel::State::Running) autosaver_->keepFolder();
  autosaver_->flush();
  event->accept();
}

QString MainWindow::fsmFileFilter() {
  return tr("FSM files (*.fsm);;FSM strings (*.txt);;All files (*)");
}

QString MainWindow::withFsmSuffix(const QString& path) {
  if (path.isEmpty() || !QFileInfo(path).suffix().isEmpty()) return path;
  return path + QStringLiteral(".fsm");
}

bool MainWindow::newFsm() {
  if (!confirmDiscard(tr("New design"))) return false;
  editor_->newDesign();
  return true;
}

bool MainWindow::openFsmFile(const QString& path, QString* error) {
  if (!confirmDiscard(tr("Open %1").arg(QFileInfo(path).fileName()))) return false;
  QString message;
  if (!editor_->openFile(path, &message)) {
    statusBar()->showMessage(message);
    if (error) *error = message;
    return false;
  }
  updateRecentMenu();
  return true;
}

bool MainWindow::saveFsmTo(const QString& chosen, QString* error) {
  const QString path = withFsmSuffix(chosen);
  QString message;
  if (!editor_->saveFile(path, &message)) {
    if (error) *error = message;
    return false;
  }
  updateRecentMenu();
  statusBar()->showMessage(tr("Saved %1").arg(path), 5000);
  return true;
}

void MainWindow::openFsmDialog() {
  const QString path = QFileDialog::getOpenFileName(this, tr("Open FSM"), {}, fsmFileFilter());
  if (path.isEmpty()) return;
  QString error;
  if (!openFsmFile(path, &error) && !error.isEmpty()) QMessageBox::warning(this, tr("Open FSM"), error);
}

bool MainWindow::saveFsm(bool choose_path) {
  QString path = editor_->currentFile();
  if (choose_path || path.isEmpty()) {
    QFileDialog dialog(this, tr("Save FSM"));
    dialog.setAcceptMode(QFileDialog::AcceptSave);
    dialog.setNameFilters(fsmFileFilter().split(";;"));
    dialog.setDefaultSuffix("fsm");
    if (!path.isEmpty()) dialog.selectFile(path);
    if (dialog.exec() != QDialog::Accepted || dialog.selectedFiles().isEmpty()) return false;
    path = dialog.selectedFiles().first();
  }
  QString error;
  if (!saveFsmTo(path, &error)) {
    QMessageBox::warning(this, tr("Save FSM"), error);
    return false;
  }
  return true;
}

void MainWindow::saveLayout() {
  QSettings settings = studio_settings();
  settings.setValue(kGeometryKey, saveGeometry());
  settings.setValue(kStateKey, saveState(kLayoutVersion));
  QVariantList split;
  for (int size : split_->sizes()) split << size;
  settings.setValue(kSplitKey, split);
}

bool MainWindow::restoreLayout() {
  QSettings settings = studio_settings();
  if (!settings.contains(kStateKey)) return false;
  restoreGeometry(settings.value(kGeometryKey).toByteArray());
  const bool state = restoreState(settings.value(kStateKey).toByteArray(), kLayoutVersion);
  QList<int> split;
  for (const QVariant& v : settings.value(kSplitKey).toList()) split << v.toInt();
  if (split.size() == 2 && split[0] > 0 && split[1] > 0) split_->setSizes(split);
  layout_restored_ = state;
  return state;
}

void MainWindow::applyDefaultSizes() {
  // the editor and the arena get the room, the docks a strip each; on a laptop screen the strips
  // are narrower and the editor gets a little more than half, so the graph's labels stay readable
  const bool small = width() < 1600;
  resizeDocks({findChild<QDockWidget*>("taskDock")}, {small ? 215 : 270}, Qt::Horizontal);
  resizeDocks({findChild<QDockWidget*>("testDock")}, {small ? 215 : 260}, Qt::Vertical);
  const int central = split_->width();
  const int editor = central * (small ? 56 : 50) / 100;
  split_->setSizes({editor, central - editor});
}

void MainWindow::resetLayout() {
  restoreState(default_state_, kLayoutVersion);
  for (QDockWidget* d : findChildren<QDockWidget*>()) d->show();
  findChild<QDockWidget*>("testDock")->raise();
  applyDefaultSizes();
}

bool MainWindow::recoverDesign(const Autosaver::Orphan& orphan, QString* error) {
  views::FsmFileContent content;
  QString message;
  if (!views::parse_fsm_file(orphan.fsm_json, tr("the autosaved design"), &content, &message)) {
    if (error) *error = message;
    return false;
  }
  // the original file, if it is still there, becomes the file Save writes; the recovered
  // design replaces it as one undoable, unsaved edit
  if (!orphan.original_file.isEmpty() && QFileInfo::exists(orphan.original_file))
    editor_->openFile(orphan.original_file);
  if (!editor_->document()->replaceFsm(content.fsm, content.positions)) {
    if (error) *error = editor_->message();
    return false;
  }
  statusBar()->showMessage(tr("Recovered the design autosaved at %1").arg(orphan.saved.toLocalTime().toString()), 10000);
  return true;
}

bool MainWindow::resumeSessionRecord(const QString& path, QString* error) {
  auto summary = SessionRecord::read(path.toStdString());
  if (!summary) {
    if (error) *error = QString::fromStdString(summary.error().message);
    return false;
  }
  if (summary->submitted) {
    if (error) *error = tr("%1: the session was already submitted").arg(path);
    return false;
  }
  if (!loadTask(QString::fromStdString(summary->task_id), error)) return false;
  if (!summary->last_fsm.empty() && !loadDesign(QString::fromStdString(summary->last_fsm), error)) return false;
  if (!sessions_->resumeSession(path)) {
    if (error) *error = tr("%1: the session could not be resumed").arg(path);
    return false;
  }
  findChild<QDockWidget*>("sessionDock")->raise();
  return true;
}

int MainWindow::offerRecovery() {
  return offer_crash_recovery(*this, QFileInfo(autosaver_->folder()).path(), recovery_question_,
                              [this](const QString& title, const QString& message) {
                                statusBar()->showMessage(tr("%1: %2 (kept for the next start)").arg(title, message));
                              });
}

QList<QPair<QString, QString>> MainWindow::shortcutList() const {
  QList<QPair<QString, QString>> list;
  QStringList seen;
  for (QAction* a : findChildren<QAction*>()) {
    if (a->shortcut().isEmpty()) continue;
    const QString name = a->text().remove('&').remove(QStringLiteral("…"));
    QStringList all;
    for (const QKeySequence& k : a->shortcuts()) all << k.toString(QKeySequence::NativeText);
    const QString keys = all.join(tr(" or "));
    if (seen.contains(name + keys)) continue;
    seen << name + keys;
    list.append({name, keys});
  }
  std::sort(list.begin(), list.end());
  return list;
}

void MainWindow::showShortcuts() {
  QDialog dialog(this);
  dialog.setWindowTitle(tr("Keyboard shortcuts"));
  const auto list = shortcutList();
  auto* table = new QTableWidget(static_cast<int>(list.size()), 2);
  table->setHorizontalHeaderLabels({tr("Action"), tr("Shortcut")});
  for (int r = 0; r < list.size(); ++r) {
    table->setItem(r, 0, new QTableWidgetItem(list[r].first));
    table->setItem(r, 1, new QTableWidgetItem(list[r].second));
  }
  table->setEditTriggers(QAbstractItemView::NoEditTriggers);
  table->verticalHeader()->hide();
  table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
  table->horizontalHeader()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close);
  connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
  auto* layout = new QVBoxLayout(&dialog);
  layout->addWidget(new QLabel(tr("Space plays and pauses wherever the focus is, except in a text field.")));
  layout->addWidget(table);
  layout->addWidget(buttons);
  dialog.resize(460, 520);
  dialog.exec();
}

void MainWindow::showAbout() {
  QMessageBox::about(this, tr("About AutoMoDe Studio"),
                     tr("<b>AutoMoDe Studio</b> %1<br>Design control software for robot swarms, after "
                        "AutoMoDe-Chocolate (Francesca et al., Swarm Intelligence 2015).<br><br>"
                        "Documentation: %2<br>Settings: %3<br>Autosave: %4")
                         .arg(QStringLiteral(AUTOMODE_VERSION), docs_dir(), studio_settings().fileName(),
                              QFileInfo(autosaver_->folder()).path()));
}

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  file->addAction(tr("&New FSM"), QKeySequence::New, this, [this] { newFsm(); });
  file->addAction(tr("&Open FSM…"), QKeySequence::Open, this, &MainWindow::openFsmDialog);
  file->addAction(tr("&Save FSM"), QKeySequence::Save, this, [this] { saveFsm(false); });
  file->addAction(tr("Save FSM &As…"), QKeySequence::SaveAs, this, [this] { saveFsm(true); });
  recent_ = file->addMenu(tr("Recent files"));
  updateRecentMenu();
  file->addAction(tr("&Import string…"), this, [this] {
    if (!confirmDiscard(tr("Import a string"))) return;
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
  file->addAction(tr("Export graph as TikZ…"), this, [this] {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export TikZ"), {}, tr("LaTeX (*.tex)"));
    QString error;
    if (!path.isEmpty() && !editor_->exportTikz(path, &error)) QMessageBox::warning(this, tr("Export"), error);
  });
  file->addSeparator();
  // close() runs closeEvent, which asks before anything is lost
  file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

  QMenu* edit = menuBar()->addMenu(tr("&Edit"));
  edit->addAction(editor_->undoAction());
  edit->addAction(editor_->redoAction());
  edit->addAction(editor_->deleteAction());
  edit->addAction(editor_->autoLayoutAction());
  edit->addSeparator();
  for (QAction* a : {editor_->copyAction(), editor_->pasteAction(), editor_->duplicateAction(), editor_->selectAllAction()})
    edit->addAction(a);

  view_ = menuBar()->addMenu(tr("&View"));
  for (QAction* toggle : dockToggles()) view_->addAction(toggle);
  view_->addSeparator();
  for (QAction* a : {editor_->zoomInAction(), editor_->zoomOutAction(), editor_->fitAction()}) view_->addAction(a);
  view_->addSeparator();
  view_->addAction(tr("&Reset layout"), this, &MainWindow::resetLayout);

  // the arena's actions carry the application-wide playback shortcuts (Space, step, reset, speed, fit)
  QMenu* run = menuBar()->addMenu(tr("&Run"));
  for (QAction* a : arena_->playbackActions()) run->addAction(a);

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&Keyboard shortcuts"), QKeySequence::HelpContents, this, &MainWindow::showShortcuts);
  help->addAction(tr("&Studio guide (docs/studio.md)"), this, [] {
    QDesktopServices::openUrl(QUrl::fromLocalFile(docs_dir() + "/studio.md"));
  });
  help->addAction(tr("&About AutoMoDe Studio"), this, &MainWindow::showAbout);
}

void MainWindow::updateRecentMenu() {
  recent_->clear();
  for (const QString& path : editor_->recentFiles()) {
    recent_->addAction(path, this, [this, path] { openFsmFile(path); });
  }
  recent_->setEnabled(!recent_->isEmpty());
}

}  // namespace automode::studio
