#pragma once
/// The live arena: a World (cached as a pixmap per size, zoom and pan), the latest ArenaSnapshot
/// with its overlays and trails, a caption (time, F, seed) and the state legend. Wheel zooms
/// around the cursor, dragging pans, double-click resets the view.
#include <QPixmap>
#include <QPointF>
#include <QPolygonF>
#include <QStringList>
#include <QWidget>
#include <memory>
#include <optional>
#include <vector>

#include "simulation/world.h"
#include "views/arena_painter.h"
#include "views/arena_snapshot.h"
#include "views/arena_transform.h"

namespace automode::views {

class ArenaView : public QWidget {
  Q_OBJECT

 public:
  explicit ArenaView(QWidget* parent = nullptr);

  /// the task's world (null: an empty background); clears the snapshot and the trails
  void setWorld(std::shared_ptr<const World> world);
  std::shared_ptr<const World> world() const { return world_; }
  /// shows `snapshot` and appends each robot's position to its trail; a snapshot of an earlier tick
  /// than the last one (a new run, a seek backwards) restarts the trails, the same tick adds nothing
  void setSnapshot(const ArenaSnapshot& snapshot);
  const std::optional<ArenaSnapshot>& snapshot() const { return snapshot_; }
  void clearTrails();
  const std::vector<QPolygonF>& trails() const { return trails_; }

  void setOverlays(ArenaOverlays overlays);
  ArenaOverlays overlays() const { return overlays_; }
  /// legend rows, one per PFSM state in index order (e.g. "0 exploration"); empty hides it
  void setStateLabels(QStringList labels);
  QStringList stateLabels() const { return labels_; }
  /// the time / F / seed caption (on by default)
  void setCaptionVisible(bool on);

  /// the current world ↔ pixel mapping (viewport = the widget's rect)
  const ArenaTransform& transform() const { return transform_; }
  /// zoom 1, no pan
  void resetView();
  /// where the legend's swatch of `row` is painted, in widget pixels
  QRectF legendSwatchRect(int row) const;

  QSize sizeHint() const override { return {480, 480}; }
  QSize minimumSizeHint() const override { return {120, 120}; }

 signals:
  /// zoom or pan changed (by the user or resetView)
  void viewChanged();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;

 private:
  QPointF legendOrigin() const { return {6, 6}; }
  void syncTransform();
  const QPixmap& worldLayer();

  std::shared_ptr<const World> world_;
  std::optional<ArenaSnapshot> snapshot_;
  std::vector<QPolygonF> trails_;
  int trail_tick_ = -1;  ///< tick of the trails' last points (−1: none)
  ArenaOverlays overlays_;
  QStringList labels_;
  bool caption_ = true;
  ArenaTransform transform_;

  // the cached static layer and what it was painted for
  QPixmap layer_;
  ArenaTransform layer_transform_;
  double layer_dpr_ = 0;
  bool layer_regions_ = false;
  const World* layer_world_ = nullptr;
  bool layer_valid_ = false;

  std::optional<QPointF> drag_from_;
};

}  // namespace automode::views
