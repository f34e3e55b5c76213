#pragma once
/// The graph view of the FSM editor: state nodes and transition arrows drawn from an FsmDocument,
/// edited with the mouse (drag to move, Shift- or right-drag to connect, double-click to add,
/// Delete to remove). The scene is rebuilt from the document on every change.
#include <QGraphicsView>
#include <QPointF>
#include <QSizeF>
#include <QVector>

class QGraphicsItem;
class QGraphicsLineItem;
class QPainter;

namespace automode::views {

class FsmDocument;

class FsmCanvas : public QGraphicsView {
  Q_OBJECT

 public:
  explicit FsmCanvas(FsmDocument* document, QWidget* parent = nullptr);

  FsmDocument* document() const { return document_; }

  /// behaviour of a state added by double-click on empty canvas (default: exploration)
  int currentBehaviour() const { return current_behaviour_; }
  void setCurrentBehaviour(int behaviour) { current_behaviour_ = behaviour; }
  /// condition of a transition drawn by dragging (default: views::default_condition())
  int currentCondition() const { return current_condition_; }
  void setCurrentCondition(int condition) { current_condition_ = condition; }

  /// -1 when no state is selected
  int selectedState() const { return selected_state_; }
  /// the selected edge's state and index, -1 when no edge is selected
  int selectedEdgeState() const { return selected_edge_ >= 0 ? selected_state_ : -1; }
  int selectedEdgeIndex() const { return selected_edge_; }
  /// these emit stateSelected / edgeSelected / selectionCleared
  void selectState(int state);
  void selectEdge(int state, int edge);
  void clearSelection();
  /// removes the selected state or edge through the document; false when nothing is selected
  bool deleteSelection();

  /// a free place for a new state: right of the rightmost node
  QPointF freePosition() const;
  /// a scene point on the drawn edge (the middle of its curve), for hit tests and tests
  QPointF edgePoint(int state, int edge) const;
  /// size of the node ellipse of state as drawn
  QSizeF nodeSize(int state) const;
  /// the drawing's bounding rectangle with a margin, in scene coordinates
  QRectF graphRect() const;
  /// zooms out just enough for the whole graph to be visible (never beyond 1:1) and centres it;
  /// before the canvas is shown, it happens when it is
  void fitGraph();
  /// view scale (1 = one pixel per scene unit); Ctrl+wheel zooms
  double zoom() const;
  void setZoom(double zoom);

  /// paints the graph as drawn, without the selection highlight, into target (SVG/PNG export)
  void paintGraph(QPainter* painter, const QRectF& target);

 signals:
  void stateSelected(int state);
  void edgeSelected(int state, int edge);
  void selectionCleared();

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;

 private:
  enum class Drag { None, Move, Connect };
  struct Hit {
    int state = -1;
    int edge = -1;  ///< -1: the node of state (if any)
  };

  void documentChanged();
  void rebuild();
  void addNode(int state, QPointF centre);
  void addEdge(int state, int edge, const QPointF& from, const QPointF& to, double bend);
  Hit hitAt(const QPoint& view_pos) const;
  QPointF nodeCentre(int state) const;  // the document's position, or the dragged one
  void cancelDrag();

  FsmDocument* document_;
  int current_behaviour_ = 0;
  int current_condition_;
  int selected_state_ = -1;
  int selected_edge_ = -1;
  bool exporting_ = false;
  bool fit_pending_ = false;
  bool user_zoomed_ = false;  ///< Ctrl+wheel used: stop fitting the graph on resize

  // what the last rebuild drew, to notice structural changes that invalidate the selection
  int drawn_states_ = 0;
  QVector<int> drawn_edges_;
  QVector<QSizeF> node_sizes_;
  QVector<QVector<QPointF>> edge_points_;

  Drag drag_ = Drag::None;
  int drag_state_ = -1;
  bool drag_started_ = false;
  QPoint press_view_;
  QPointF press_scene_;
  QPointF drag_offset_;   // node centre minus press point
  QPointF drag_position_; // the moved node's centre while dragging
  QGraphicsLineItem* rubber_ = nullptr;
};

}  // namespace automode::views
