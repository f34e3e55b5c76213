#include "views/fsm_canvas.h"

#include <QApplication>
#include <QFontMetricsF>
#include <QGraphicsEllipseItem>
#include <QGraphicsLineItem>
#include <QGraphicsPathItem>
#include <QGraphicsPolygonItem>
#include <QGraphicsRectItem>
#include <QGraphicsScene>
#include <QGraphicsSimpleTextItem>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainterPathStroker>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "core/modules/module_registry.h"
#include "views/fsm_defaults.h"
#include "views/fsm_document.h"
#include "views/fsm_edge_geometry.h"
#include "views/fsm_labels.h"
#include "views/state_colours.h"

namespace automode::views {

namespace {

// QGraphicsItem::data keys naming what an item draws
constexpr int kKindKey = 0, kStateKey = 1, kEdgeKey = 2;
constexpr int kNodeKind = 1, kEdgeKind = 2;

constexpr double kMinNodeWidth = 110;
constexpr double kNodePadding = 28;
constexpr double kInitialRing = 5;  // the initial state's second ellipse, as DOT's doublecircle
constexpr double kFreeSpacing = 220;
const QColor kEdgeColour(70, 70, 70);
const QColor kSelectionColour(0, 0, 0);

// a transition's curve, clickable a few pixels either side of its thin stroke
class EdgePathItem : public QGraphicsPathItem {
 public:
  using QGraphicsPathItem::QGraphicsPathItem;
  QPainterPath shape() const override {
    QPainterPathStroker stroker;
    stroker.setWidth(10);
    return stroker.createStroke(path());
  }
};

void tag(QGraphicsItem* item, int kind, int state, int edge = -1) {
  item->setData(kKindKey, kind);
  item->setData(kStateKey, state);
  item->setData(kEdgeKey, edge);
}

QColor text_colour_on(const QColor& fill) {
  const double luminance = 0.299 * fill.red() + 0.587 * fill.green() + 0.114 * fill.blue();
  return luminance > 140 ? Qt::black : Qt::white;
}

// a centred text item as child of parent
QGraphicsSimpleTextItem* centred_text(const QString& text, const QFont& font, const QColor& colour, QPointF centre,
                                      QGraphicsItem* parent) {
  auto* item = new QGraphicsSimpleTextItem(text, parent);
  item->setFont(font);
  item->setBrush(colour);
  const QRectF r = item->boundingRect();
  item->setPos(centre - r.center());
  return item;
}

}  // namespace

FsmCanvas::FsmCanvas(FsmDocument* document, QWidget* parent)
    : QGraphicsView(parent), document_(document), current_condition_(default_condition()) {
  setScene(new QGraphicsScene(this));
  setRenderHint(QPainter::Antialiasing);
  setContextMenuPolicy(Qt::PreventContextMenu);  // the right button draws transitions
  setFocusPolicy(Qt::StrongFocus);
  setDragMode(QGraphicsView::NoDrag);
  setSceneRect(QRectF(-150, -150, 700, 450));
  setToolTip(tr("Double-click: add a state · drag: move · Shift- or right-drag between states: add a "
                "transition · Delete: remove the selection"));
  connect(document_, &FsmDocument::changed, this, &FsmCanvas::documentChanged);
  rebuild();
}

QPointF FsmCanvas::nodeCentre(int state) const {
  if (drag_ == Drag::Move && drag_started_ && state == drag_state_) return drag_position_;
  return document_->position(state);
}

QSizeF FsmCanvas::nodeSize(int state) const {
  return state >= 0 && state < node_sizes_.size() ? node_sizes_[state] : QSizeF();
}

QPointF FsmCanvas::edgePoint(int state, int edge) const {
  if (state < 0 || state >= edge_points_.size() || edge < 0 || edge >= edge_points_[state].size()) return {};
  return edge_points_[state][edge];
}

QRectF FsmCanvas::graphRect() const { return scene()->itemsBoundingRect().adjusted(-16, -16, 16, 16); }

QPointF FsmCanvas::freePosition() const {
  const int n = document_->stateCount();
  if (n == 0) return QPointF(0, 0);
  int rightmost = 0;
  for (int i = 1; i < n; ++i)
    if (document_->position(i).x() > document_->position(rightmost).x()) rightmost = i;
  return document_->position(rightmost) + QPointF(kFreeSpacing, 0);
}

// ---- drawing

void FsmCanvas::rebuild() {
  scene()->clear();
  rubber_ = nullptr;
  const Pfsm& fsm = document_->fsm();
  const int n = static_cast<int>(fsm.states.size());
  const QFontMetricsF metrics(font());
  QFont small = font();
  small.setPointSizeF(std::max(6.0, font().pointSizeF() * 0.85));
  const QFontMetricsF small_metrics(small);

  node_sizes_.clear();
  for (int i = 0; i < n; ++i) {
    const QString params = params_text(find_behaviour(fsm.states[i].behaviour), fsm.states[i].params);
    const double w = std::max({kMinNodeWidth, metrics.horizontalAdvance(state_label(fsm, i)) + kNodePadding,
                               small_metrics.horizontalAdvance(params) + kNodePadding});
    QSizeF size(w, params.isEmpty() ? 44 : 58);
    node_sizes_.push_back(size);
  }

  const auto bends = edge_bends(fsm);
  edge_points_ = QVector<QVector<QPointF>>(n);
  drawn_edges_.clear();
  for (int i = 0; i < n; ++i) {
    drawn_edges_.push_back(static_cast<int>(fsm.states[i].edges.size()));
    for (int j = 0; j < static_cast<int>(fsm.states[i].edges.size()); ++j) {
      const int target = fsm.states[i].edges[j].target;
      edge_points_[i].push_back(QPointF());
      if (target < 0 || target >= n) continue;
      addEdge(i, j, nodeCentre(i), nodeCentre(target), bends[i][j]);
    }
  }
  for (int i = 0; i < n; ++i) addNode(i, nodeCentre(i));
  drawn_states_ = n;

  if (drag_ == Drag::None && !exporting_)
    setSceneRect(sceneRect().united(scene()->itemsBoundingRect().adjusted(-150, -150, 150, 150)));
}

void FsmCanvas::addNode(int state, QPointF centre) {
  const Pfsm& fsm = document_->fsm();
  const QSizeF size = node_sizes_[state];
  const QRectF rect(centre - QPointF(size.width() / 2, size.height() / 2), size);
  const QColor fill = state_colour(state);
  const bool selected = !exporting_ && state == selected_state_ && selected_edge_ < 0;
  QPen pen(selected ? kSelectionColour : fill.darker(160), selected ? 3 : 1.5);
  if (selected) pen.setStyle(Qt::DashLine);

  auto* node = scene()->addEllipse(rect, pen, fill);
  node->setZValue(2);
  tag(node, kNodeKind, state);
  if (state == 0) {
    auto* ring = scene()->addEllipse(rect.adjusted(-kInitialRing, -kInitialRing, kInitialRing, kInitialRing),
                                     QPen(fill.darker(160), 1.5), Qt::NoBrush);
    ring->setZValue(2);
    ring->setToolTip(tr("initial state"));
    tag(ring, kNodeKind, state);
  }
  const QString params = params_text(find_behaviour(fsm.states[state].behaviour), fsm.states[state].params);
  const QColor ink = text_colour_on(fill);
  QFont bold = font();
  bold.setBold(state == 0);
  const double label_y = params.isEmpty() ? 0 : -8;
  centred_text(state_label(fsm, state), bold, ink, centre + QPointF(0, label_y), node);
  if (!params.isEmpty()) {
    QFont small = font();
    small.setPointSizeF(std::max(6.0, font().pointSizeF() * 0.85));
    centred_text(params, small, ink, centre + QPointF(0, 11), node);
  }
}

void FsmCanvas::addEdge(int state, int edge, const QPointF& from, const QPointF& to, double bend) {
  const Pfsm& fsm = document_->fsm();
  const PfsmEdge& e = fsm.states[state].edges[edge];
  auto ring = [](int i, QSizeF s) { return i == 0 ? s + QSizeF(2 * kInitialRing, 2 * kInitialRing) : s; };
  // the curve goes round the nodes it does not join
  std::vector<NodeEllipse> others;
  for (int k = 0; k < static_cast<int>(fsm.states.size()); ++k)
    if (k != state && k != e.target) others.push_back({nodeCentre(k), ring(k, node_sizes_[k])});
  const double routed = clear_bend(from, to, bend, others);
  const EdgeShape shape =
      edge_shape(from, ring(state, node_sizes_[state]), to, ring(e.target, node_sizes_[e.target]), routed);
  edge_points_[state][edge] = shape.label;
  const bool selected = !exporting_ && state == selected_state_ && edge == selected_edge_;
  const QColor colour = selected ? kSelectionColour : kEdgeColour;

  auto* path = new EdgePathItem(shape.path);
  path->setPen(QPen(colour, selected ? 3 : 1.6));
  path->setZValue(0);
  tag(path, kEdgeKind, state, edge);
  scene()->addItem(path);
  auto* arrow = scene()->addPolygon(shape.arrow, QPen(colour, 1), colour);
  arrow->setZValue(0);
  tag(arrow, kEdgeKind, state, edge);

  const ModuleSpec* condition = find_condition(e.condition);
  QString text = condition_label(e.condition);
  if (const QString params = params_text(condition, e.params); !params.isEmpty()) text += "\n" + params;
  QFont small = font();
  small.setPointSizeF(std::max(6.0, font().pointSizeF() * 0.85));
  auto* label = new QGraphicsSimpleTextItem(text);
  label->setFont(small);
  label->setBrush(QColor(30, 30, 30));
  const QRectF box = label->boundingRect().adjusted(-4, -2, 4, 2);
  auto* background = scene()->addRect(box, QPen(colour, selected ? 2 : 0.8), QColor(255, 255, 255, 235));
  label->setParentItem(background);
  background->setPos(shape.label - box.center());
  background->setZValue(1);
  tag(background, kEdgeKind, state, edge);
}

// ---- selection

void FsmCanvas::selectState(int state) {
  if (state < 0 || state >= document_->stateCount()) return clearSelection();
  selected_state_ = state;
  selected_edge_ = -1;
  rebuild();
  emit stateSelected(state);
}

void FsmCanvas::selectEdge(int state, int edge) {
  if (state < 0 || state >= document_->stateCount() || edge < 0 ||
      edge >= static_cast<int>(document_->fsm().states[state].edges.size()))
    return clearSelection();
  selected_state_ = state;
  selected_edge_ = edge;
  rebuild();
  emit edgeSelected(state, edge);
}

void FsmCanvas::clearSelection() {
  const bool had = selected_state_ >= 0;
  selected_state_ = selected_edge_ = -1;
  if (had) rebuild();
  emit selectionCleared();
}

bool FsmCanvas::deleteSelection() {
  const int state = selected_state_, edge = selected_edge_;
  if (state < 0) return false;
  clearSelection();
  return edge >= 0 ? document_->removeEdge(state, edge) : document_->removeState(state);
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
    emit selectionCleared();
  }
  rebuild();
}

double FsmCanvas::zoom() const { return transform().m11(); }

void FsmCanvas::setZoom(double zoom) {
  zoom = std::clamp(zoom, 0.2, 3.0);
  setTransform(QTransform::fromScale(zoom, zoom));
}

void FsmCanvas::fitGraph() {
  if (document_->stateCount() == 0) return;
  // a hidden canvas has no size yet: fit when it is shown and laid out
  fit_pending_ = !isVisible() || viewport()->width() < 50 || viewport()->height() < 50;
  if (fit_pending_) return;
  const QRectF graph = graphRect();
  const QSizeF port = viewport()->size();
  const double fit = std::min(port.width() / graph.width(), port.height() / graph.height());
  setZoom(std::min(1.0, fit));
  centerOn(graph.center());
}

void FsmCanvas::paintGraph(QPainter* painter, const QRectF& target) {
  exporting_ = true;
  rebuild();
  scene()->render(painter, target, graphRect());
  exporting_ = false;
  rebuild();
}

// ---- mouse and keys

FsmCanvas::Hit FsmCanvas::hitAt(const QPoint& view_pos) const {
  for (QGraphicsItem* item : items(view_pos))
    for (QGraphicsItem* it = item; it; it = it->parentItem())
      if (it->data(kKindKey).isValid())
        return {it->data(kStateKey).toInt(), it->data(kKindKey).toInt() == kEdgeKind ? it->data(kEdgeKey).toInt() : -1};
  return {};
}

void FsmCanvas::cancelDrag() {
  drag_ = Drag::None;
  drag_state_ = -1;
  drag_started_ = false;
  if (rubber_) {
    delete rubber_;
    rubber_ = nullptr;
  }
}

void FsmCanvas::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  cancelDrag();
  press_view_ = event->pos();
  press_scene_ = mapToScene(press_view_);
  const Hit hit = hitAt(press_view_);
  const bool left = event->button() == Qt::LeftButton, right = event->button() == Qt::RightButton;
  const bool connect = right || (left && (event->modifiers() & Qt::ShiftModifier));
  if (hit.state >= 0 && hit.edge < 0 && (left || right)) {
    selectState(hit.state);
    drag_state_ = hit.state;
    if (connect) {
      drag_ = Drag::Connect;
    } else {
      drag_ = Drag::Move;
      drag_position_ = document_->position(hit.state);
      drag_offset_ = drag_position_ - press_scene_;
    }
  } else if (hit.state >= 0 && (left || right)) {
    selectEdge(hit.state, hit.edge);
  } else if (left) {
    clearSelection();
  }
  event->accept();
}

void FsmCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return QGraphicsView::mouseMoveEvent(event);
  event->accept();
  if (!drag_started_ && (event->pos() - press_view_).manhattanLength() < QApplication::startDragDistance()) return;
  drag_started_ = true;
  const QPointF at = mapToScene(event->pos());
  if (drag_ == Drag::Move) {
    drag_position_ = at + drag_offset_;
    rebuild();
  } else {
    if (!rubber_) {
      rubber_ = scene()->addLine(QLineF(), QPen(kSelectionColour, 1.5, Qt::DashLine));
      rubber_->setZValue(3);
    }
    rubber_->setLine(QLineF(nodeCentre(drag_state_), at));
  }
}

void FsmCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return QGraphicsView::mouseReleaseEvent(event);
  event->accept();
  const Drag drag = drag_;
  const int from = drag_state_;
  const bool started = drag_started_ ||
                       (event->pos() - press_view_).manhattanLength() >= QApplication::startDragDistance();
  const QPointF moved_to = mapToScene(event->pos()) + drag_offset_;
  cancelDrag();
  if (drag == Drag::Move) {
    // the whole drag is one undo step
    if (started) document_->moveState(from, moved_to);
    rebuild();
    return;
  }
  rebuild();
  if (!started) return;
  const Hit hit = hitAt(event->pos());
  if (hit.state < 0 || hit.edge >= 0) return;  // released on nothing: no transition
  if (document_->addEdge(from, hit.state, current_condition_))
    selectEdge(from, static_cast<int>(document_->fsm().states[from].edges.size()) - 1);
}

void FsmCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  event->accept();
  if (event->button() != Qt::LeftButton) return;
  cancelDrag();
  if (hitAt(event->pos()).state >= 0) return;
  if (document_->addState(current_behaviour_, mapToScene(event->pos()))) selectState(document_->stateCount() - 1);
}

void FsmCanvas::resizeEvent(QResizeEvent* event) {
  QGraphicsView::resizeEvent(event);
  if (fit_pending_ || !user_zoomed_) fitGraph();  // follow the window until the user zooms
}

void FsmCanvas::showEvent(QShowEvent* event) {
  QGraphicsView::showEvent(event);
  if (fit_pending_) fitGraph();
}

void FsmCanvas::wheelEvent(QWheelEvent* event) {
  if (!(event->modifiers() & Qt::ControlModifier)) return QGraphicsView::wheelEvent(event);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
  user_zoomed_ = true;
  setZoom(zoom() * std::pow(1.0015, event->angleDelta().y()));
  setTransformationAnchor(QGraphicsView::AnchorViewCenter);
  event->accept();
}

void FsmCanvas::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) {
    if (deleteSelection()) return event->accept();
  } else if (event->key() == Qt::Key_Escape) {
    cancelDrag();
    clearSelection();
    return event->accept();
  }
  QGraphicsView::keyPressEvent(event);
}

}  // namespace automode::views
