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
  /// replaces the trails (trails[i] = robot i's positions up to `tick`, e.g. rebuilt from a run's
  /// history); later snapshots append to them
  void setTrails(std::vector<QPolygonF> trails, int tick);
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

  /// the robot ringed as selected (0-based index), -1 for none; emits robotSelected on a change
  int selectedRobot() const { return selected_; }
  void setSelectedRobot(int robot);
  /// the robot drawn under `pixel` in the current snapshot, or -1
  int robotAt(QPointF pixel) const;
  /// keep the selected robot at the view's centre, snapshot after snapshot (a drag turns it off)
  void setFollowSelected(bool on);
  bool followSelected() const { return follow_; }

  QSize sizeHint() const override { return {480, 480}; }
  QSize minimumSizeHint() const override { return {120, 120}; }

 signals:
  /// zoom or pan changed (by the user or resetView)
  void viewChanged();
  /// the selection changed (a click on a robot or on empty floor, or setSelectedRobot); -1 for none
  void robotSelected(int robot);
  /// following was turned on or off (off also when the user drags the view)
  void followChanged(bool on);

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
  /// pans so the selected robot sits at the viewport's centre (follow mode)
  void centreOnSelected();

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
  QPointF press_at_;
  bool dragged_ = false;  ///< the press moved beyond the drag distance: a pan, not a click
  int selected_ = -1;
  bool follow_ = false;
};

}  // namespace automode::views
