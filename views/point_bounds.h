#pragma once
/// The smallest rectangle holding a set of canvas points (node centres), for fitting and pasting.
#include <QPointF>
#include <QRectF>
#include <QVector>

namespace automode::views {

inline QRectF bounds_of(const QVector<QPointF>& points) {
  QRectF r;
  for (const QPointF& p : points) r = r.isNull() ? QRectF(p, QSizeF(0, 0)) : r.united(QRectF(p, QSizeF(0, 0)));
  return r;
}

}  // namespace automode::views
