#include "views/arena_view.h"

#include <QApplication>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>
#include <cmath>

namespace automode::views {

ArenaView::ArenaView(QWidget* parent) : QWidget(parent) {
  setAttribute(Qt::WA_OpaquePaintEvent);  // the world layer covers every pixel
  setMouseTracking(false);
  setFocusPolicy(Qt::WheelFocus);
  syncTransform();
}

void ArenaView::setWorld(std::shared_ptr<const World> world) {
  world_ = std::move(world);
  setSelectedRobot(-1);  // another task: index i is not the same robot
  snapshot_.reset();
  trails_.clear();
  trail_tick_ = -1;
  layer_valid_ = false;
  syncTransform();
  update();
}

void ArenaView::setSnapshot(const ArenaSnapshot& snapshot) {
  const bool restart = trail_tick_ >= 0 && snapshot.tick < trail_tick_;
  if (restart || trails_.size() != snapshot.robots.size()) trails_.assign(snapshot.robots.size(), {});
  if (snapshot.tick != trail_tick_ || restart) {
    for (size_t i = 0; i < snapshot.robots.size(); ++i)
      trails_[i] << QPointF(snapshot.robots[i].pose.x, snapshot.robots[i].pose.y);
    trail_tick_ = snapshot.tick;
  }
  snapshot_ = snapshot;
  if (follow_) centreOnSelected();
  update();
}

void ArenaView::setTrails(std::vector<QPolygonF> trails, int tick) {
  trails_ = std::move(trails);
  trail_tick_ = trails_.empty() ? -1 : tick;
  update();
}

void ArenaView::setSelectedRobot(int robot) {
  if (robot < 0) robot = -1;
  if (robot == selected_) return;
  selected_ = robot;
  if (follow_) centreOnSelected();
  update();
  emit robotSelected(selected_);
  if (selected_ < 0) setFollowSelected(false);  // nothing to follow
}

int ArenaView::robotAt(QPointF pixel) const { return snapshot_ ? robot_at(transform_, *snapshot_, pixel) : -1; }

void ArenaView::setFollowSelected(bool on) {
  if (on == follow_) return;
  follow_ = on;
  if (follow_) centreOnSelected();
  update();
  emit followChanged(on);
}

void ArenaView::centreOnSelected() {
  if (!snapshot_ || selected_ < 0 || selected_ >= static_cast<int>(snapshot_->robots.size())) return;
  syncTransform();
  const Pose& pose = snapshot_->robots[static_cast<size_t>(selected_)].pose;
  const QPointF offset = transform_.viewport().center() - transform_.toPixel({pose.x, pose.y});
  if (offset.manhattanLength() < 1e-9) return;
  transform_.panBy(offset);
  emit viewChanged();
}

void ArenaView::clearTrails() {
  for (QPolygonF& t : trails_) t.clear();
  trail_tick_ = -1;
  update();
}

void ArenaView::setOverlays(ArenaOverlays overlays) {
  if (overlays == overlays_) return;
  overlays_ = overlays;
  update();
}

void ArenaView::setStateLabels(QStringList labels) {
  labels_ = std::move(labels);
  update();
}

void ArenaView::setCaptionVisible(bool on) {
  caption_ = on;
  update();
}

void ArenaView::resetView() {
  transform_.reset();
  update();
  emit viewChanged();
}

QRectF ArenaView::legendSwatchRect(int row) const { return state_legend_swatch(legendOrigin(), row); }

void ArenaView::syncTransform() {
  transform_.setViewport(QRectF(rect()));
  transform_.setWorldHalfExtent(world_ ? world_half_extent(*world_) : 1.4);
}

const QPixmap& ArenaView::worldLayer() {
  const double dpr = devicePixelRatioF();
  if (layer_valid_ && layer_transform_ == transform_ && layer_dpr_ == dpr && layer_regions_ == overlays_.region &&
      layer_world_ == world_.get())
    return layer_;
  layer_ = QPixmap(size() * dpr);
  layer_.setDevicePixelRatio(dpr);
  {
    QPainter p(&layer_);
    if (world_) paint_world(p, transform_, *world_, overlays_.region);
    else paint_arena(p, transform_, nullptr, nullptr, overlays_);
  }
  layer_transform_ = transform_;
  layer_dpr_ = dpr;
  layer_regions_ = overlays_.region;
  layer_world_ = world_.get();
  layer_valid_ = true;
  return layer_;
}

void ArenaView::paintEvent(QPaintEvent*) {
  syncTransform();
  QPainter p(this);
  p.drawPixmap(0, 0, worldLayer());
  if (snapshot_) {
    paint_robots(p, transform_, *snapshot_, overlays_, trails_);
    paint_selection_ring(p, transform_, *snapshot_, selected_);
    if (caption_) paint_snapshot_caption(p, QRectF(rect()), *snapshot_);
  }
  paint_state_legend(p, legendOrigin(), labels_);
}

void ArenaView::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  syncTransform();
  if (follow_) centreOnSelected();
}

void ArenaView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0) return event->ignore();
  syncTransform();
  transform_.zoomAround(event->position(), std::pow(1.2, steps));
  if (follow_) centreOnSelected();  // the followed robot stays in the middle, paused or not
  event->accept();
  update();
  emit viewChanged();
}

void ArenaView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton || event->button() == Qt::MiddleButton) {
    drag_from_ = press_at_ = event->position();
    dragged_ = false;
    event->accept();
  } else {
    QWidget::mousePressEvent(event);
  }
}

void ArenaView::mouseMoveEvent(QMouseEvent* event) {
  if (!drag_from_) return QWidget::mouseMoveEvent(event);
  // a click that wobbles a pixel or two still selects: the pan starts beyond the drag distance
  if (!dragged_ && (event->position() - press_at_).manhattanLength() < QApplication::startDragDistance())
    return event->accept();
  if (!dragged_) {
    dragged_ = true;
    setCursor(Qt::ClosedHandCursor);
    setFollowSelected(false);  // the user takes the view over
    transform_.panBy(event->position() - press_at_);
  } else {
    transform_.panBy(event->position() - *drag_from_);
  }
  drag_from_ = event->position();
  event->accept();
  update();
  emit viewChanged();
}

void ArenaView::mouseReleaseEvent(QMouseEvent* event) {
  if (!drag_from_) return QWidget::mouseReleaseEvent(event);
  drag_from_.reset();
  unsetCursor();
  event->accept();
  if (!dragged_ && event->button() == Qt::LeftButton) setSelectedRobot(robotAt(event->position()));
  dragged_ = false;
}

void ArenaView::mouseDoubleClickEvent(QMouseEvent* event) {
  drag_from_.reset();
  unsetCursor();
  event->accept();
  resetView();
}

}  // namespace automode::views
