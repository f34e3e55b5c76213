// FsmCanvas: the context menus (empty canvas, a state, a transition) and behaviours dropped from
// the palette.
#include <QContextMenuEvent>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMenu>
#include <QMimeData>

#include "core/modules/module_registry.h"
#include "views/fsm_canvas.h"
#include "views/fsm_clipboard.h"
#include "views/fsm_defaults.h"
#include "views/fsm_document.h"
#include "views/fsm_labels.h"
#include "views/fsm_palette.h"

namespace automode::views {

void FsmCanvas::contextMenuEvent(QContextMenuEvent* event) {
  event->accept();
  if (event->reason() == QContextMenuEvent::Mouse) return;  // the right button's release opens it
  // the menu key: at the selected node, else at the middle of the view
  QPoint at = viewport()->rect().center();
  if (selected_state_ >= 0 && selected_edge_ < 0) at = mapFromScene(document_->position(selected_state_));
  else if (selected_state_ >= 0) at = mapFromScene(edgePoint(selected_state_, selected_edge_));
  showContextMenu(at);
}

void FsmCanvas::showContextMenu(const QPoint& view_pos) {
  std::unique_ptr<QMenu> menu(contextMenuAt(view_pos, this));
  menu->exec(viewport()->mapToGlobal(view_pos));
}

QMenu* FsmCanvas::contextMenuAt(const QPoint& view_pos, QWidget* parent) {
  auto* menu = new QMenu(parent);
  const Hit hit = hitAt(view_pos);
  const QPointF at = mapToScene(view_pos);
  const Pfsm& fsm = document_->fsm();
  if (hit.state < 0) {
    for (const ModuleSpec& b : behaviours()) {
      const int id = b.id;
      QAction* add = menu->addAction(tr("Add %1 here").arg(qstr(b.label)), this, [this, id, at] {
        if (document_->addState(id, at)) selectState(document_->stateCount() - 1);
      });
      add->setEnabled(document_->stateCount() < kMaxStates);
    }
    menu->addSeparator();
    const QMimeData* data = QGuiApplication::clipboard()->mimeData();
    menu->addAction(tr("Paste here"), this, [this, at] { paste(at); })
        ->setEnabled(data && (data->hasFormat(kStatesMimeType) || data->hasText()));
    menu->addAction(tr("Select all"), this, &FsmCanvas::selectAll)->setEnabled(document_->stateCount() > 0);
    menu->addAction(tr("Fit to view"), this, &FsmCanvas::fitGraph)->setEnabled(document_->stateCount() > 0);
    return menu;
  }
  if (hit.edge >= 0) {
    const int s = hit.state, e = hit.edge;
    if (selected_state_ != s || selected_edge_ != e) selectEdge(s, e);
    QMenu* conditions_menu = menu->addMenu(tr("Condition"));
    for (const ModuleSpec& c : conditions()) {
      const int id = c.id;
      QAction* a = conditions_menu->addAction(qstr(c.label), this, [this, s, e, id] { document_->setCondition(s, e, id); });
      a->setCheckable(true);
      a->setChecked(fsm.states[s].edges[e].condition == id);
    }
    menu->addSeparator();
    menu->addAction(tr("Delete transition"), this, [this, s, e] {
      clearSelection();
      document_->removeEdge(s, e);
    });
    return menu;
  }
  const int s = hit.state;
  if (!isSelected(s) || selected_edge_ >= 0) selectState(s);
  const int count = static_cast<int>(selectedStates().size());
  menu->addAction(tr("Make initial"), this, [this, s] {
    if (document_->makeInitial(s)) selectState(0);
  })->setEnabled(s != 0);
  QMenu* targets = menu->addMenu(tr("Add transition to"));
  for (int t = 0; t < static_cast<int>(fsm.states.size()); ++t) {
    if (t == s) continue;  // no self-loops in the design space
    targets->addAction(state_label(fsm, t), this, [this, s, t] {
      if (document_->addEdge(s, t, current_condition_))
        selectEdge(s, static_cast<int>(document_->fsm().states[s].edges.size()) - 1);
    });
  }
  targets->setEnabled(!targets->isEmpty() && static_cast<int>(fsm.states[s].edges.size()) < kMaxEdges);
  menu->addSeparator();
  menu->addAction(count > 1 ? tr("Duplicate %1 states").arg(count) : tr("Duplicate"), this,
                  &FsmCanvas::duplicateSelection);
  menu->addAction(count > 1 ? tr("Copy %1 states").arg(count) : tr("Copy"), this, &FsmCanvas::copySelection);
  menu->addAction(count > 1 ? tr("Delete %1 states").arg(count) : tr("Delete"), this, &FsmCanvas::deleteSelection);
  return menu;
}

void FsmCanvas::dragEnterEvent(QDragEnterEvent* event) {
  if (event->mimeData()->hasFormat(kBehaviourMimeType)) event->acceptProposedAction();
  else event->ignore();
}

void FsmCanvas::dragMoveEvent(QDragMoveEvent* event) {
  if (event->mimeData()->hasFormat(kBehaviourMimeType)) event->acceptProposedAction();
  else event->ignore();
}

void FsmCanvas::dropEvent(QDropEvent* event) {
  if (!event->mimeData()->hasFormat(kBehaviourMimeType)) return event->ignore();
  bool ok = false;
  const int behaviour = event->mimeData()->data(kBehaviourMimeType).toInt(&ok);
  if (!ok) return event->ignore();
  event->acceptProposedAction();
  // the state's centre where the behaviour was dropped
  if (document_->addState(behaviour, mapToScene(event->position().toPoint())))
    selectState(document_->stateCount() - 1);
}

}  // namespace automode::views
