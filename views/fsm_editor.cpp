#include "views/fsm_editor.h"

#include <QAction>
#include <QFileInfo>
#include <QImage>
#include <QLabel>
#include <QPainter>
#include <QSaveFile>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QSvgGenerator>
#include <QUndoStack>
#include <QVBoxLayout>

#include <cmath>

#include "core/fsm/fsm_reader.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/fsm_file.h"
#include "views/fsm_inspector.h"
#include "views/fsm_layout.h"
#include "views/fsm_palette.h"
#include "views/fsm_problems.h"
#include "views/fsm_text_pane.h"
#include "views/fsm_tikz.h"

namespace automode::views {

namespace {

constexpr char kRecentKey[] = "recentFiles";
constexpr double kPngScale = 2;

QSettings studio_settings() { return QSettings("AutoMoDe", "Studio"); }

}  // namespace

FsmEditor::FsmEditor(QWidget* parent) : QWidget(parent), document_(new FsmDocument(this)) {
  palette_ = new FsmPalette(this);
  canvas_ = new FsmCanvas(document_, this);
  inspector_ = new FsmInspector(document_, this);
  text_ = new FsmTextPane(document_, this);
  problems_ = new FsmProblems(document_, text_, this);
  message_ = new QLabel(this);
  message_->setWordWrap(true);
  message_->setStyleSheet("color: #b00020;");

  // palette above the inspector in one narrow column, so the graph gets the width. The inspector
  // scrolls: its controls change with the selection, and a wider minimum would make the splitter
  // squeeze the canvas (which then moved under the user's eyes)
  auto* inspector_scroll = new QScrollArea(this);
  inspector_scroll->setWidget(inspector_);
  inspector_scroll->setWidgetResizable(true);
  inspector_scroll->setFrameShape(QFrame::NoFrame);
  inspector_scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);  // it narrows, it does not scroll sideways
  inspector_scroll->setMinimumWidth(120);
  auto* side = new QSplitter(Qt::Vertical, this);
  side->addWidget(palette_);
  side->addWidget(inspector_scroll);
  side->setSizes({150, 400});
  auto* row = new QSplitter(Qt::Horizontal, this);
  row->addWidget(side);
  row->addWidget(canvas_);
  row->setStretchFactor(0, 0);
  row->setStretchFactor(1, 1);
  row->setSizes({175, 600});
  row->setCollapsible(1, false);  // the side column collapses (drag its handle left), the graph never
  auto* bottom = new QSplitter(Qt::Horizontal, this);
  bottom->addWidget(text_);
  bottom->addWidget(problems_);
  bottom->setStretchFactor(0, 3);
  bottom->setStretchFactor(1, 2);
  auto* column = new QSplitter(Qt::Vertical, this);
  column->addWidget(row);
  column->addWidget(bottom);
  column->setStretchFactor(0, 1);
  column->setStretchFactor(1, 0);
  column->setSizes({1000, 110});  // about five lines of the string: the graph gets the height
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->addWidget(column, 1);
  layout->addWidget(message_);

  // actions
  QUndoStack* stack = document_->undoStack();
  undo_ = stack->createUndoAction(this, tr("&Undo"));
  undo_->setShortcut(QKeySequence("Ctrl+Z"));
  redo_ = stack->createRedoAction(this, tr("&Redo"));
  redo_->setShortcut(QKeySequence("Ctrl+Shift+Z"));
  delete_ = new QAction(tr("&Delete"), this);
  delete_->setShortcuts({QKeySequence(Qt::Key_Delete), QKeySequence(Qt::Key_Backspace)});
  delete_->setEnabled(false);
  layout_ = new QAction(tr("Auto &layout"), this);
  layout_->setShortcut(QKeySequence("Ctrl+Shift+L"));
  copy_ = new QAction(tr("&Copy states"), this);
  copy_->setShortcut(QKeySequence::Copy);
  copy_->setEnabled(false);
  paste_ = new QAction(tr("&Paste states"), this);
  paste_->setShortcut(QKeySequence::Paste);
  duplicate_ = new QAction(tr("D&uplicate states"), this);
  duplicate_->setShortcut(QKeySequence("Ctrl+D"));
  duplicate_->setEnabled(false);
  select_all_ = new QAction(tr("Select &all states"), this);
  select_all_->setShortcut(QKeySequence::SelectAll);
  zoom_in_ = new QAction(tr("Zoom &in"), this);
  zoom_in_->setShortcuts({QKeySequence("Ctrl++"), QKeySequence("Ctrl+=")});
  zoom_out_ = new QAction(tr("Zoom &out"), this);
  zoom_out_->setShortcut(QKeySequence("Ctrl+-"));
  fit_ = new QAction(tr("&Fit graph to view"), this);
  fit_->setShortcut(QKeySequence("Ctrl+0"));
  for (QAction* a : {undo_, redo_, delete_, layout_, copy_, paste_, duplicate_, select_all_, zoom_in_, zoom_out_, fit_})
    a->setShortcutContext(Qt::WidgetWithChildrenShortcut);
  addAction(undo_);
  addAction(redo_);
  addAction(layout_);
  addAction(zoom_in_);
  addAction(zoom_out_);
  addAction(fit_);
  // Delete, copy, paste and select all only on the canvas: in the text and the spin boxes they edit text
  for (QAction* a : {delete_, copy_, paste_, duplicate_, select_all_}) canvas_->addAction(a);
  connect(delete_, &QAction::triggered, canvas_, &FsmCanvas::deleteSelection);
  connect(copy_, &QAction::triggered, canvas_, &FsmCanvas::copySelection);
  connect(paste_, &QAction::triggered, canvas_, &FsmCanvas::pasteAtCursor);
  connect(duplicate_, &QAction::triggered, canvas_, &FsmCanvas::duplicateSelection);
  connect(select_all_, &QAction::triggered, canvas_, &FsmCanvas::selectAll);
  connect(zoom_in_, &QAction::triggered, canvas_, &FsmCanvas::zoomIn);
  connect(zoom_out_, &QAction::triggered, canvas_, &FsmCanvas::zoomOut);
  connect(fit_, &QAction::triggered, canvas_, &FsmCanvas::fitGraph);
  connect(layout_, &QAction::triggered, this, [this] {
    QString error;
    if (document_->autoLayout(&error)) canvas_->fitGraph();
  });
  connect(text_, &FsmTextPane::applied, canvas_, &FsmCanvas::fitGraph);  // a typed FSM is shown whole

  // selection: canvas → inspector, and back when the inspector moves the shown state
  connect(canvas_, &FsmCanvas::stateSelected, this, [this](int s) {
    inspector_->showState(s);
    for (QAction* a : {delete_, copy_, duplicate_}) a->setEnabled(true);
  });
  connect(canvas_, &FsmCanvas::edgeSelected, this, [this](int s, int e) {
    inspector_->showEdge(s, e);
    delete_->setEnabled(true);
    copy_->setEnabled(false);
    duplicate_->setEnabled(false);
  });
  connect(canvas_, &FsmCanvas::selectionCleared, this, [this] {
    inspector_->clear();
    for (QAction* a : {delete_, copy_, duplicate_}) a->setEnabled(false);
  });
  connect(canvas_, &FsmCanvas::message, this, &FsmEditor::showMessage);
  // a problem of the document selects its state or transition; one of the string being typed
  // names indices of that string, which the graph does not show yet
  connect(problems_, &FsmProblems::problemActivated, this, [this](int s, int e, bool from_text) {
    if (from_text) return text_->editor()->setFocus();
    if (e >= 0) canvas_->selectEdge(s, e);
    else canvas_->selectState(s);
  });
  connect(inspector_, &FsmInspector::selectionRequested, this,
          [this](int s, int e) { e < 0 ? canvas_->selectState(s) : canvas_->selectEdge(s, e); });

  // palette
  canvas_->setCurrentBehaviour(palette_->currentBehaviour());
  canvas_->setCurrentCondition(palette_->currentCondition());
  connect(palette_, &FsmPalette::currentBehaviourChanged, canvas_, &FsmCanvas::setCurrentBehaviour);
  connect(palette_, &FsmPalette::currentConditionChanged, canvas_, &FsmCanvas::setCurrentCondition);
  // a palette item double-clicked (a drag onto the canvas adds where it is dropped: FsmCanvas)
  connect(palette_, &FsmPalette::behaviourActivated, this, [this](int behaviour) {
    if (document_->addState(behaviour, canvas_->freePosition())) canvas_->selectState(document_->stateCount() - 1);
  });

  connect(document_, &FsmDocument::refused, this, &FsmEditor::showMessage);
  connect(inspector_, &FsmInspector::refused, this, &FsmEditor::showMessage);
  connect(document_, &FsmDocument::changed, this, [this] {
    message_->clear();
    emit designChanged(canonical());
  });
}

QString FsmEditor::canonical() const { return document_->canonical(); }
QString FsmEditor::message() const { return message_->text(); }
bool FsmEditor::isModified() const { return !document_->undoStack()->isClean(); }

void FsmEditor::showMessage(const QString& message) { message_->setText(message); }

bool FsmEditor::fail(const QString& message, QString* error) {
  if (error) *error = message;
  showMessage(message);
  return false;
}

void FsmEditor::setCurrentFile(const QString& path) {
  current_file_ = path;
  document_->undoStack()->setClean();
  addRecentFile(path);
  emit currentFileChanged(path);
}

bool FsmEditor::openFile(const QString& path, QString* error) {
  FsmFileContent content;
  QString message;
  if (!load_fsm_file(path, &content, &message)) return fail(message, error);
  QString refusal;
  const auto catch_refusal =
      connect(document_, &FsmDocument::refused, this, [&refusal](const QString& m) { refusal = m; });
  canvas_->clearSelection();
  const bool ok = document_->reset(content.fsm, content.positions);
  disconnect(catch_refusal);
  if (!ok) return fail(path + ": " + refusal, error);
  setCurrentFile(path);
  canvas_->fitGraph();
  return true;
}

void FsmEditor::newDesign() {
  canvas_->clearSelection();
  document_->reset(Pfsm{});
  current_file_.clear();
  document_->undoStack()->setClean();
  emit currentFileChanged(current_file_);
}

bool FsmEditor::saveFile(const QString& path, QString* error) {
  QString message;
  if (!save_fsm_file(path, document_->fsm(), document_->positions(), &message)) return fail(message, error);
  setCurrentFile(path);
  return true;
}

bool FsmEditor::importString(const QString& text, QString* error) {
  auto read = read_fsm(text.toStdString());
  if (!read) return fail(tr("Import: %1").arg(QString::fromStdString(read.error().message)), error);
  QString refusal;
  const auto catch_refusal =
      connect(document_, &FsmDocument::refused, this, [&refusal](const QString& m) { refusal = m; });
  const bool ok = document_->replaceFsm(read->fsm);  // laid out anew, labels included
  disconnect(catch_refusal);
  if (!ok) return fail(refusal, error);
  canvas_->fitGraph();
  return true;
}

bool FsmEditor::exportSvg(const QString& path, QString* error) {
  if (document_->stateCount() == 0) return fail(tr("%1: nothing to export, the FSM has no state").arg(path), error);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail(tr("%1: cannot write (%2)").arg(path, file.errorString()), error);
  const QRectF source = canvas_->graphRect();
  QSvgGenerator svg;
  svg.setOutputDevice(&file);
  svg.setSize(source.size().toSize());
  svg.setViewBox(QRectF(QPointF(0, 0), source.size()));
  svg.setTitle(tr("AutoMoDe PFSM"));
  svg.setDescription(canonical());
  QPainter painter;
  if (!painter.begin(&svg)) return fail(tr("%1: cannot paint the SVG").arg(path), error);
  canvas_->paintGraph(&painter, QRectF(QPointF(0, 0), source.size()));
  painter.end();
  if (!file.commit()) return fail(tr("%1: cannot write (%2)").arg(path, file.errorString()), error);
  return true;
}

bool FsmEditor::exportPng(const QString& path, QString* error) {
  if (document_->stateCount() == 0) return fail(tr("%1: nothing to export, the FSM has no state").arg(path), error);
  const QRectF source = canvas_->graphRect();
  QImage image(QSize(static_cast<int>(std::ceil(source.width() * kPngScale)),
                     static_cast<int>(std::ceil(source.height() * kPngScale))),
               QImage::Format_ARGB32_Premultiplied);
  image.fill(Qt::white);
  {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    canvas_->paintGraph(&painter, QRectF(QPointF(0, 0), QSizeF(image.size())));
  }
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly)) return fail(tr("%1: cannot write (%2)").arg(path, file.errorString()), error);
  if (!image.save(&file, "PNG") || !file.commit())
    return fail(tr("%1: cannot write the PNG (%2)").arg(path, file.errorString()), error);
  return true;
}

QString FsmEditor::tikz() const {
  FsmDrawing drawing;
  drawing.fsm = document_->fsm();
  drawing.centres = document_->positions();
  const int n = document_->stateCount();
  for (int i = 0; i < n; ++i) {
    drawing.sizes.push_back(canvas_->nodeSize(i));
    QVector<QPainterPath> paths;
    QVector<QPointF> labels;
    for (int j = 0; j < static_cast<int>(drawing.fsm.states[i].edges.size()); ++j) {
      paths.push_back(canvas_->edgePath(i, j));
      labels.push_back(canvas_->edgePoint(i, j));
    }
    drawing.edges.push_back(paths);
    drawing.labels.push_back(labels);
  }
  return fsm_tikz(drawing, canonical());
}

bool FsmEditor::exportTikz(const QString& path, QString* error) {
  if (document_->stateCount() == 0) return fail(tr("%1: nothing to export, the FSM has no state").arg(path), error);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly | QIODevice::Text))
    return fail(tr("%1: cannot write (%2)").arg(path, file.errorString()), error);
  file.write(tikz().toUtf8());
  if (!file.commit()) return fail(tr("%1: cannot write (%2)").arg(path, file.errorString()), error);
  return true;
}

QStringList FsmEditor::recentFiles() const { return studio_settings().value(kRecentKey).toStringList(); }

void FsmEditor::addRecentFile(const QString& path) {
  const QString absolute = QFileInfo(path).absoluteFilePath();
  QSettings settings = studio_settings();
  QStringList files = settings.value(kRecentKey).toStringList();
  files.removeAll(absolute);
  files.prepend(absolute);
  while (files.size() > kMaxRecentFiles) files.removeLast();
  settings.setValue(kRecentKey, files);
  emit recentFilesChanged(files);
}

}  // namespace automode::views
