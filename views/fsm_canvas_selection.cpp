// FsmCanvas: the selection (one or several states, or an edge), deletion, and copy, paste and
// duplicate of states with their transitions through the system clipboard (views/fsm_clipboard.h).
#include <QApplication>
#include <QClipboard>
#include <QCursor>
#include <QMimeData>
#include <algorithm>
#include <memory>

#include "views/fsm_canvas.h"
#include "views/fsm_clipboard.h"
#include "views/fsm_document.h"
#include "views/point_bounds.h"

namespace automode::views {

namespace {
const QPointF kDuplicateOffset(40, 90);  // below and a little right of the original: clear of its node
}  // namespace

bool FsmCanvas::isSelected(int state) const {
  return state >= 0 && (state == selected_state_ || also_selected_.contains(state));
}

QVector<int> FsmCanvas::selectedStates() const {
  if (selected_state_ < 0 || selected_edge_ >= 0) return {};
  QVector<int> states = also_selected_;
  states.push_back(selected_state_);
  std::sort(states.begin(), states.end());
  return states;
}

void FsmCanvas::emitSelection() {
  if (selected_state_ < 0) emit selectionCleared();
  else if (selected_edge_ >= 0) emit edgeSelected(selected_state_, selected_edge_);
  else emit stateSelected(selected_state_);
}

void FsmCanvas::selectState(int state) {
  if (state < 0 || state >= document_->stateCount()) return clearSelection();
  selected_state_ = state;
  selected_edge_ = -1;
  also_selected_.clear();
  rebuild();
  emit stateSelected(state);
}

void FsmCanvas::selectEdge(int state, int edge) {
  if (state < 0 || state >= document_->stateCount() || edge < 0 ||
      edge >= static_cast<int>(document_->fsm().states[state].edges.size()))
    return clearSelection();
  selected_state_ = state;
  selected_edge_ = edge;
  also_selected_.clear();
  rebuild();
  emit edgeSelected(state, edge);
}

void FsmCanvas::clearSelection() {
  const bool had = selected_state_ >= 0;
  selected_state_ = selected_edge_ = -1;
  also_selected_.clear();
  if (had) rebuild();
  emit selectionCleared();
}

void FsmCanvas::toggleState(int state) {
  if (state < 0 || state >= document_->stateCount()) return;
  if (selected_edge_ >= 0 || selected_state_ < 0) return selectState(state);
  if (isSelected(state)) {
    QVector<int> rest = selectedStates();
    rest.removeAll(state);
    selected_state_ = rest.isEmpty() ? -1 : rest.takeLast();
    also_selected_ = rest;
  } else {
    also_selected_.push_back(selected_state_);
    selected_state_ = state;
  }
  rebuild();
  emitSelection();
}

void FsmCanvas::selectAll() {
  const int n = document_->stateCount();
  if (n == 0) return;
  also_selected_.clear();
  for (int i = 0; i < n - 1; ++i) also_selected_.push_back(i);
  selected_state_ = n - 1;
  selected_edge_ = -1;
  rebuild();
  emit stateSelected(selected_state_);
}

bool FsmCanvas::deleteSelection() {
  const int state = selected_state_, edge = selected_edge_;
  if (state < 0) return false;
  const QVector<int> states = selectedStates();
  clearSelection();
  if (edge >= 0) return document_->removeEdge(state, edge);
  return states.size() == 1 ? document_->removeState(state) : document_->removeStates(states);
}

void FsmCanvas::documentChanged() {
  const Pfsm& fsm = document_->fsm();
  const int n = static_cast<int>(fsm.states.size());
  // a change of the structure under the selection makes its indices mean something else
  bool stale = false;
  if (selected_state_ >= 0) {
    stale = n != drawn_states_ || selected_state_ >= n;
    if (!stale && selected_edge_ >= 0) {
      const int edges = static_cast<int>(fsm.states[selected_state_].edges.size());
      stale = edges != drawn_edges_.value(selected_state_, -1) || selected_edge_ >= edges;
    }
  }
  if (drag_ != Drag::None && (drag_state_ >= n)) cancelDrag();
  if (stale) {
    selected_state_ = selected_edge_ = -1;
    also_selected_.clear();
    emit selectionCleared();
  }
  rebuild();
  updateSceneRect();
}

// ---- clipboard

bool FsmCanvas::copySelection() {
  const QVector<int> states = selectedStates();
  if (states.isEmpty()) {
    emit message(tr("Copy: select one or more states first (Ctrl+click adds a state to the selection)"));
    return false;
  }
  const FsmClip clip = copy_states(document_->fsm(), document_->positions(), states, document_->id());
  QGuiApplication::clipboard()->setMimeData(clip_mime_data(clip));
  return true;
}

bool FsmCanvas::pasteClip(const QMimeData* data, std::optional<QPointF> at, QPointF offset) {
  QString error;
  const std::optional<FsmClip> clip = read_clip(data, &error);
  if (!clip) {
    emit message(tr("Paste: %1").arg(error));
    return false;
  }
  const bool same = !clip->source.isEmpty() && clip->source == document_->id();
  if (at) {
    offset = *at - bounds_of(clip->positions).center();
  } else if (!same || offset.isNull()) {
    // beside the graph: the group's left edge where freePosition would put a state
    const QRectF group = bounds_of(clip->positions);
    const QRectF graph = bounds_of(document_->positions());
    offset = document_->stateCount() == 0 ? -group.topLeft()
                                          : QPointF(freePosition().x(), graph.top()) - group.topLeft();
  }
  const int before = document_->stateCount();
  const PastedStates pasted = paste_states(*clip, before, same, offset);
  const QString what = pasted.states.size() == 1 ? tr("Paste a state") : tr("Paste %1 states").arg(pasted.states.size());
  if (!document_->appendStates(pasted.states, pasted.positions, what)) return false;
  // the copies become the selection
  also_selected_.clear();
  for (int i = before; i < document_->stateCount() - 1; ++i) also_selected_.push_back(i);
  selected_state_ = document_->stateCount() - 1;
  selected_edge_ = -1;
  rebuild();
  emit stateSelected(selected_state_);
  if (pasted.dropped > 0)
    emit message(tr("Paste: %n transition(s) to states that were not copied left out (they belong to another design)",
                    nullptr, pasted.dropped));
  return true;
}

bool FsmCanvas::paste(std::optional<QPointF> at) {
  return pasteClip(QGuiApplication::clipboard()->mimeData(), at, QPointF());
}

bool FsmCanvas::pasteAtCursor() {
  const QPoint cursor = viewport()->mapFromGlobal(QCursor::pos());
  if (viewport()->rect().contains(cursor) && underMouse()) return paste(mapToScene(cursor));
  return paste();
}

bool FsmCanvas::duplicateSelection() {
  const QVector<int> states = selectedStates();
  if (states.isEmpty()) {
    emit message(tr("Duplicate: select one or more states first"));
    return false;
  }
  // through a private QMimeData, not the clipboard: duplicating leaves what the user copied alone
  const FsmClip clip = copy_states(document_->fsm(), document_->positions(), states, document_->id());
  std::unique_ptr<QMimeData> data(clip_mime_data(clip));
  return pasteClip(data.get(), std::nullopt, kDuplicateOffset);
}

// ---- view

}  // namespace automode::views
