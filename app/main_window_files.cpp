// MainWindow: the design's files and the work-never-lost rules: the title, the unsaved-changes
// questions before quit, open, new and a task change, autosave on every edit, crash recovery.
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

}  // namespace automode::studio
