// MainWindow: its menus, the Help dialogs, and the dock layout saved, restored and reset.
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
#include "core/version.h"
#include "views/fsm_document.h"
#include "views/fsm_editor.h"
#include "views/fsm_file.h"
#include "views/arena_view.h"
#include "views/robot_inspector.h"

namespace automode::studio {

namespace {
QSettings studio_settings() { return QSettings("AutoMoDe", "Studio"); }
constexpr char kGeometryKey[] = "window/geometry";
constexpr char kStateKey[] = "window/state";
constexpr char kSplitKey[] = "window/split";

QString docs_dir() { return QStringLiteral(AUTOMODE_DOCS_DIR); }
}  // namespace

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
                         .arg(QString::fromLatin1(kAutomodeVersion), docs_dir(), studio_settings().fileName(),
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
