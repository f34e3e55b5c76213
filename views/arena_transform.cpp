#include "views/arena_transform.h"

#include <algorithm>
#include <cmath>

namespace automode::views {

void ArenaTransform::setZoom(double zoom) {
  if (!std::isfinite(zoom)) return;
  zoom_ = std::clamp(zoom, kMinZoom, kMaxZoom);
}

void ArenaTransform::reset() {
  zoom_ = 1.0;
  pan_ = {};
}

double ArenaTransform::scale() const {
  const double side = std::min(viewport_.width(), viewport_.height());
  return std::max(side, 1.0) / (2 * worldHalfExtent()) * zoom_;
}

QPointF ArenaTransform::toPixel(QPointF world) const {
  const double s = scale();
  const QPointF c = centre();
  return {c.x() + s * world.x(), c.y() - s * world.y()};  // screen y grows downwards
}

QPointF ArenaTransform::toWorld(QPointF pixel) const {
  const double s = scale();
  const QPointF c = centre();
  return {(pixel.x() - c.x()) / s, (c.y() - pixel.y()) / s};
}

QTransform ArenaTransform::toQTransform() const {
  const double s = scale();
  const QPointF c = centre();
  return QTransform(s, 0, 0, -s, c.x(), c.y());
}

void ArenaTransform::zoomAround(QPointF pixel, double factor) {
  if (!(factor > 0) || !std::isfinite(factor)) return;
  const QPointF world = toWorld(pixel);
  setZoom(zoom_ * factor);
  // choose the pan that maps `world` back onto `pixel`
  const double s = scale();
  const QPointF c(pixel.x() - s * world.x(), pixel.y() + s * world.y());
  pan_ = c - viewport_.center();
}

}  // namespace automode::views
