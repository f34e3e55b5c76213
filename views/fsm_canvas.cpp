#include "views/fsm_canvas.h"

#include <QApplication>
#include <QCursor>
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
#include <QScrollBar>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <memory>

#include "core/modules/module_registry.h"
#include "views/fsm_defaults.h"
#include "views/fsm_document.h"
#include "views/fsm_edge_geometry.h"
#include "views/fsm_labels.h"
#include "views/fsm_layout.h"
#include "views/fsm_node_size.h"
#include "views/fsm_palette.h"
#include "views/point_bounds.h"
#include "views/state_colours.h"

namespace automode::views {

namespace {

// QGraphicsItem::data keys naming what an item draws
constexpr int kKindKey = 0, kStateKey = 1, kEdgeKey = 2;
constexpr int kNodeKind = 1, kEdgeKind = 2;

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
  // the right button also draws transitions: a menu opens on a right click that did not drag
  // (mouseReleaseEvent), and from the keyboard's menu key (contextMenuEvent)
  setContextMenuPolicy(Qt::DefaultContextMenu);
  setFocusPolicy(Qt::StrongFocus);
  setDragMode(QGraphicsView::NoDrag);
  setAcceptDrops(true);
  viewport()->setAcceptDrops(true);  // a behaviour dragged from the palette
  setTransformationAnchor(QGraphicsView::AnchorViewCenter);
  setResizeAnchor(QGraphicsView::AnchorViewCenter);  // a pane resized keeps the middle of the view
  setSceneRect(QRectF(-150, -150, 700, 450));
  setToolTip(tr("Double-click or drop a behaviour from the palette: add a state · drag: move · Shift- or right-drag "
                "between states: add a transition · right-click: menu · drag empty canvas or middle-drag: pan · "
                "Ctrl+wheel: zoom · Ctrl+click: select several · Delete: remove the selection"));
  connect(document_, &FsmDocument::changed, this, &FsmCanvas::documentChanged);
  rebuild();
  updateSceneRect();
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

QRectF FsmCanvas::edgeLabelRect(int state, int edge) const {
  if (state < 0 || state >= edge_labels_.size() || edge < 0 || edge >= edge_labels_[state].size()) return {};
  return edge_labels_[state][edge];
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
  node_sizes_.clear();
  for (int i = 0; i < n; ++i) node_sizes_.push_back(state_node_size(fsm, i, font()));  // as Graphviz lays them out

  const auto bends = edge_bends(fsm);
  edge_points_ = QVector<QVector<QPointF>>(n);
  edge_paths_ = QVector<QVector<QPainterPath>>(n);
  edge_labels_ = QVector<QVector<QRectF>>(n);
  drawn_edges_.clear();
  for (int i = 0; i < n; ++i) {
    drawn_edges_.push_back(static_cast<int>(fsm.states[i].edges.size()));
    for (int j = 0; j < static_cast<int>(fsm.states[i].edges.size()); ++j) {
      const int target = fsm.states[i].edges[j].target;
      edge_points_[i].push_back(QPointF());
      edge_paths_[i].push_back(QPainterPath());
      edge_labels_[i].push_back(QRectF());
      if (target < 0 || target >= n) continue;
      addEdge(i, j, nodeCentre(i), nodeCentre(target), bends[i][j]);
    }
  }
  for (int i = 0; i < n; ++i) addNode(i, nodeCentre(i));
  drawn_states_ = n;
}

void FsmCanvas::updateSceneRect() {
  if (drag_ != Drag::None || exporting_) return;  // a dragged node must not scroll the view under the mouse
  // a viewport's worth of room beyond the graph on every side, in scene units at this zoom
  const double z = std::max(zoom(), kMinZoom);
  const double margin = std::max(viewport()->width(), viewport()->height()) / z;
  QRectF graph = bounds_of(document_->positions()).adjusted(-150, -100, 150, 100);
  graph = graph.united(scene()->itemsBoundingRect());
  const QRectF wanted = graph.adjusted(-margin, -margin, margin, margin);
  // the scroll bars' values are view coordinates, not offsets into the rectangle: while the old
  // view lies inside the new rectangle (it does, with this margin) the view stays exactly put
  if (wanted != sceneRect()) setSceneRect(wanted);
}

void FsmCanvas::addNode(int state, QPointF centre) {
  const Pfsm& fsm = document_->fsm();
  const QSizeF size = node_sizes_[state];
  const QRectF rect(centre - QPointF(size.width() / 2, size.height() / 2), size);
  const QColor fill = state_colour(state);
  const bool selected = !exporting_ && isSelected(state) && selected_edge_ < 0;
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
  const double label_y = params.isEmpty() ? 0 : -9;
  // labels in scene units, so that what zoom does to them is known (kMinFitZoom)
  centred_text(state_label(fsm, state), canvas_font(font(), kStateFontPixels, state == 0), ink,
               centre + QPointF(0, label_y), node);
  if (!params.isEmpty())
    centred_text(params, canvas_font(font(), kDetailFontPixels), ink, centre + QPointF(0, 12), node);
}

void FsmCanvas::addEdge(int state, int edge, const QPointF& from, const QPointF& to, double bend) {
  const Pfsm& fsm = document_->fsm();
  const PfsmEdge& e = fsm.states[state].edges[edge];
  auto ring = [](int i, QSizeF s) { return i == 0 ? s + QSizeF(2 * kInitialRing, 2 * kInitialRing) : s; };
  const QSizeF from_size = ring(state, node_sizes_[state]), to_size = ring(e.target, node_sizes_[e.target]);
  EdgeShape shape;
  // Graphviz's route while both states are where it put them (not while one is dragged)
  const bool dragged = drag_ == Drag::Move && drag_started_ && (drag_state_ == state || drag_state_ == e.target);
  if (const EdgeRoute* route = document_->edgeRoute(state, edge); route && !dragged) {
    shape = route_shape(*route);
  } else {
    // the curve goes round the nodes it does not join
    std::vector<NodeEllipse> others;
    for (int k = 0; k < static_cast<int>(fsm.states.size()); ++k)
      if (k != state && k != e.target) others.push_back({nodeCentre(k), ring(k, node_sizes_[k])});
    shape = edge_shape(from, from_size, to, to_size, clear_bend(from, to, bend, others));
  }
  edge_points_[state][edge] = shape.label;
  edge_paths_[state][edge] = shape.path;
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

  auto* label = new QGraphicsSimpleTextItem(edge_label_text(e));
  label->setFont(canvas_font(font(), kDetailFontPixels));
  label->setBrush(QColor(30, 30, 30));
  const QRectF box = label->boundingRect().adjusted(-4, -2, 4, 2);
  auto* background = scene()->addRect(box, QPen(colour, selected ? 2 : 0.8), QColor(255, 255, 255, 235));
  label->setParentItem(background);
  background->setPos(shape.label - box.center());
  background->setZValue(1);
  edge_labels_[state][edge] = background->sceneBoundingRect();
  tag(background, kEdgeKind, state, edge);
}

// ---- the live overlay (drawn by views/fsm_live_overlay.cpp)

void FsmCanvas::setLiveOverlay(const FsmLiveState& state) {
  if (state == live_) return;
  live_ = state;
  viewport()->update();
}

QPainterPath FsmCanvas::edgePath(int state, int edge) const {
  if (state < 0 || state >= edge_paths_.size() || edge < 0 || edge >= edge_paths_[state].size()) return {};
  return edge_paths_[state][edge];
}

void FsmCanvas::drawBackground(QPainter* painter, const QRectF& rect) {
  QGraphicsView::drawBackground(painter, rect);
  if (live_.active()) paint_fsm_live_underlay(*painter, live_, live_geometry(*this));
}

void FsmCanvas::drawForeground(QPainter* painter, const QRectF& rect) {
  QGraphicsView::drawForeground(painter, rect);
  if (live_.active()) paint_fsm_live_overlay(*painter, live_, live_geometry(*this));
}

// ---- selection

double FsmCanvas::zoom() const { return transform().m11(); }

void FsmCanvas::setZoom(double zoom) {
  zoom = std::clamp(zoom, kMinZoom, kMaxZoom);
  setTransform(QTransform::fromScale(zoom, zoom));
  updateSceneRect();
}

void FsmCanvas::zoomIn() { setZoom(zoom() * kZoomStep); }
void FsmCanvas::zoomOut() { setZoom(zoom() / kZoomStep); }

void FsmCanvas::fitGraph() {
  if (document_->stateCount() == 0) return;
  // a hidden canvas has no size yet: fit when it is shown and laid out
  fit_pending_ = !isVisible() || viewport()->width() < 50 || viewport()->height() < 50;
  if (fit_pending_) return;
  const QRectF graph = graphRect();
  const QSizeF port = viewport()->size();
  const double fit = std::min(port.width() / graph.width(), port.height() / graph.height());
  setZoom(std::clamp(fit, kMinFitZoom, 1.0));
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
  const bool was_panning = drag_ == Drag::Pan;
  drag_ = Drag::None;
  drag_state_ = -1;
  drag_started_ = false;
  if (was_panning) viewport()->unsetCursor();
  if (rubber_) {
    delete rubber_;
    rubber_ = nullptr;
  }
}

void FsmCanvas::mousePressEvent(QMouseEvent* event) {
  setFocus(Qt::MouseFocusReason);
  cancelDrag();
  menu_pending_ = false;
  press_view_ = event->pos();
  press_scene_ = mapToScene(press_view_);
  const Hit hit = hitAt(press_view_);
  const bool left = event->button() == Qt::LeftButton, right = event->button() == Qt::RightButton;
  const bool middle = event->button() == Qt::MiddleButton;
  const bool connect = right || (left && (event->modifiers() & Qt::ShiftModifier));
  const bool toggle = left && (event->modifiers() & Qt::ControlModifier);
  menu_pending_ = right;
  if (middle || (left && hit.state < 0)) {
    // pan; a left click that does not move clears the selection on release
    drag_ = Drag::Pan;
  } else if (toggle && hit.state >= 0 && hit.edge < 0) {
    toggleState(hit.state);
  } else if (hit.state >= 0 && hit.edge < 0 && (left || right)) {
    // a right click on a state of a several-state selection keeps it for the menu
    if (!(right && isSelected(hit.state) && selected_edge_ < 0)) selectState(hit.state);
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
  }
  event->accept();
}

void FsmCanvas::mouseMoveEvent(QMouseEvent* event) {
  if (drag_ == Drag::None) return QGraphicsView::mouseMoveEvent(event);
  event->accept();
  if (!drag_started_ && (event->pos() - press_view_).manhattanLength() < QApplication::startDragDistance()) return;
  drag_started_ = true;
  menu_pending_ = false;
  if (drag_ == Drag::Pan) {
    viewport()->setCursor(Qt::ClosedHandCursor);
    const QPoint delta = event->pos() - press_view_;
    press_view_ = event->pos();
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
    verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
    return;
  }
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
  const bool menu = menu_pending_ && event->button() == Qt::RightButton;
  menu_pending_ = false;
  if (drag_ == Drag::None) {
    if (menu) return showContextMenu(event->pos());
    return QGraphicsView::mouseReleaseEvent(event);
  }
  event->accept();
  const Drag drag = drag_;
  const int from = drag_state_;
  const bool started = drag_started_ ||
                       (event->pos() - press_view_).manhattanLength() >= QApplication::startDragDistance();
  const QPointF moved_to = mapToScene(event->pos()) + drag_offset_;
  cancelDrag();
  if (drag == Drag::Pan) {
    if (!started && event->button() == Qt::LeftButton) clearSelection();
    updateSceneRect();
    return;
  }
  if (drag == Drag::Move) {
    // the whole drag is one undo step
    if (started) document_->moveState(from, moved_to);
    rebuild();
    return;
  }
  rebuild();
  if (!started) {
    if (menu) showContextMenu(event->pos());
    return;
  }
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
  QGraphicsView::resizeEvent(event);  // the resize anchor keeps the view's middle where it was
  updateSceneRect();
  if (fit_pending_) fitGraph();
}

void FsmCanvas::showEvent(QShowEvent* event) {
  QGraphicsView::showEvent(event);
  if (fit_pending_) fitGraph();
}

void FsmCanvas::wheelEvent(QWheelEvent* event) {
  if (!(event->modifiers() & Qt::ControlModifier)) return QGraphicsView::wheelEvent(event);
  setTransformationAnchor(QGraphicsView::AnchorUnderMouse);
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
  } else if (event->matches(QKeySequence::SelectAll)) {
    selectAll();
    return event->accept();
  }
  QGraphicsView::keyPressEvent(event);
}

}  // namespace automode::views
