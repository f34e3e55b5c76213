#pragma once
/// The graph view of the FSM editor: state nodes and transition arrows drawn from an FsmDocument,
/// edited with the mouse (drag to move, Shift- or right-drag to connect, double-click or a
/// behaviour dropped from the palette to add, right-click for a context menu, Delete to remove,
/// Ctrl+click to select several states). The scene is rebuilt from the document on every change;
/// the view (its centre and zoom) moves only when the user pans, zooms or fits.
///
/// Drawing: rebuild() puts the edges, then the nodes, into the scene (nodeSize, edgePath and
/// edgePoint keep what it drew); anything drawn over the graph that changes often (the live
/// overlay) goes in drawBackground (under the items: halos, flashes) and drawForeground (over
/// them: badges), so it neither rebuilds the scene nor reaches an export.
#include <QGraphicsView>
#include <QPainterPath>
#include <QPointF>
#include <QSizeF>
#include <QVector>

#include <optional>

#include "views/fsm_live_overlay.h"

class QGraphicsItem;
class QGraphicsLineItem;
class QMenu;
class QMimeData;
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

  /// the state the inspector shows (the last one clicked), -1 when no state is selected
  int selectedState() const { return selected_state_; }
  /// every selected state, ascending (several with Ctrl+click or selectAll); empty for an edge
  QVector<int> selectedStates() const;
  /// the selected edge's state and index, -1 when no edge is selected
  int selectedEdgeState() const { return selected_edge_ >= 0 ? selected_state_ : -1; }
  int selectedEdgeIndex() const { return selected_edge_; }
  /// these emit stateSelected / edgeSelected / selectionCleared
  void selectState(int state);
  void selectEdge(int state, int edge);
  void clearSelection();
  /// adds state to the selection or takes it out (Ctrl+click); the state added becomes the shown one
  void toggleState(int state);
  /// every state (Ctrl+A on the canvas)
  void selectAll();
  /// removes the selected states (one step) or edge through the document; false when nothing is selected
  bool deleteSelection();

  /// the selected states and their outgoing transitions on the system clipboard
  /// (views/fsm_clipboard.h); false when no state is selected
  bool copySelection();
  /// pastes the clipboard's states with their centre at `at` (scene), or beside the graph; one
  /// step, refused past the paper's limits. A transition to a state that was not copied is kept
  /// in the window it was copied from (it points at the same state) and dropped in another one.
  bool paste(std::optional<QPointF> at = std::nullopt);
  /// paste at the mouse when it is over the canvas, else beside the graph (Ctrl+V)
  bool pasteAtCursor();
  /// copies of the selected states beside them, with their outgoing transitions (one step)
  bool duplicateSelection();

  /// the menu of a right-click at view_pos: on empty canvas "Add <behaviour> here" for each
  /// behaviour, paste, select all, fit; on a state make initial, duplicate, copy, delete and
  /// "Add transition to"; on a transition delete and its condition. The caller owns it.
  QMenu* contextMenuAt(const QPoint& view_pos, QWidget* parent = nullptr);

  /// a free place for a new state: right of the rightmost node
  QPointF freePosition() const;
  /// a scene point on the drawn edge (the middle of its curve), for hit tests and tests
  QPointF edgePoint(int state, int edge) const;
  /// the box of an edge's label as drawn, in scene coordinates (empty if it is not drawn)
  QRectF edgeLabelRect(int state, int edge) const;
  /// size of the node ellipse of state as drawn
  QSizeF nodeSize(int state) const;
  /// the drawing's bounding rectangle with a margin, in scene coordinates
  QRectF graphRect() const;
  /// zooms out just enough for the whole graph to be visible, never beyond 1:1 and never below
  /// kMinFitZoom (a bigger graph is scrolled instead: its labels stay readable), and centres it;
  /// before the canvas is shown, it happens when it is
  void fitGraph();
  /// view scale (1 = one pixel per scene unit), kMinZoom..kMaxZoom; Ctrl+wheel zooms at the mouse
  double zoom() const;
  void setZoom(double zoom);
  /// one step of kZoomStep about the view's centre
  void zoomIn();
  void zoomOut();

  static constexpr double kMinZoom = 0.2;
  static constexpr double kMaxZoom = 3.0;
  static constexpr double kZoomStep = 1.25;
  /// the smallest zoom fitGraph chooses: at it the smallest label (views/fsm_node_size.h's
  /// 13-pixel kDetailFontPixels) is 9 pixels high on screen
  static constexpr double kMinFitZoom = 0.7;

  /// the running swarm over the graph (views/fsm_live_overlay.h): stored and repainted, never exported
  void setLiveOverlay(const FsmLiveState& state);
  const FsmLiveState& liveOverlay() const { return live_; }
  /// the drawn curve of an edge, in scene coordinates (empty if it is not drawn)
  QPainterPath edgePath(int state, int edge) const;

  /// paints the graph as drawn, without the selection highlight, into target (SVG/PNG export)
  void paintGraph(QPainter* painter, const QRectF& target);

 signals:
  void stateSelected(int state);
  void edgeSelected(int state, int edge);
  void selectionCleared();
  /// something the user should read that is not a refused edit of the document (a paste that
  /// dropped transitions, an empty clipboard); the editor shows it on its message line
  void message(const QString& text);

 protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void showEvent(QShowEvent* event) override;
  void drawBackground(QPainter* painter, const QRectF& rect) override;
  void drawForeground(QPainter* painter, const QRectF& rect) override;
  void contextMenuEvent(QContextMenuEvent* event) override;
  void dragEnterEvent(QDragEnterEvent* event) override;
  void dragMoveEvent(QDragMoveEvent* event) override;
  void dropEvent(QDropEvent* event) override;

 private:
  enum class Drag { None, Move, Connect, Pan };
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
  bool isSelected(int state) const;
  void emitSelection();
  // the scene rectangle: the graph with a viewport's worth of room on every side, so the view can
  // pan past the graph and a change of the graph never moves what the view shows
  void updateSceneRect();
  void showContextMenu(const QPoint& view_pos);
  bool pasteClip(const QMimeData* data, std::optional<QPointF> at, QPointF offset);

  FsmDocument* document_;
  int current_behaviour_ = 0;
  int current_condition_;
  int selected_state_ = -1;
  int selected_edge_ = -1;
  QVector<int> also_selected_;  ///< states selected besides selected_state_ (Ctrl+click)
  bool exporting_ = false;
  bool fit_pending_ = false;

  // what the last rebuild drew, to notice structural changes that invalidate the selection
  int drawn_states_ = 0;
  QVector<int> drawn_edges_;
  QVector<QSizeF> node_sizes_;
  QVector<QVector<QPointF>> edge_points_;
  QVector<QVector<QPainterPath>> edge_paths_;
  QVector<QVector<QRectF>> edge_labels_;
  FsmLiveState live_;

  Drag drag_ = Drag::None;
  int drag_state_ = -1;
  bool drag_started_ = false;
  QPoint press_view_;
  QPointF press_scene_;
  QPointF drag_offset_;   // node centre minus press point
  QPointF drag_position_; // the moved node's centre while dragging
  QGraphicsLineItem* rubber_ = nullptr;
  bool menu_pending_ = false;  ///< right button pressed: a menu on release unless it drags
};

}  // namespace automode::views
