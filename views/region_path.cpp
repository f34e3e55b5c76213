#include "views/region_path.h"

#include <QPolygonF>
#include <algorithm>
#include <cmath>

namespace automode::views {

QPainterPath arena_path(const Dodecagon& arena) {
  QPolygonF poly;
  for (int k = 0; k < 12; ++k) poly << QPointF(arena.vertex(k).x, arena.vertex(k).y);
  QPainterPath path;
  path.addPolygon(poly);
  path.closeSubpath();
  return path;
}

QPainterPath region_path(const Region& region, const QRectF& bounds_in) {
  QPainterPath path;
  if (const auto* c = std::get_if<Circle>(&region)) {
    path.addEllipse(QPointF(c->center.x, c->center.y), c->radius, c->radius);
  } else if (const auto* b = std::get_if<OrientedBox>(&region)) {
    const double cs = std::cos(b->yaw), sn = std::sin(b->yaw);
    QPolygonF poly;
    for (auto [sx, sy] : {std::pair{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}) {
      const double lx = sx * b->size.x / 2, ly = sy * b->size.y / 2;
      poly << QPointF(b->center.x + cs * lx - sn * ly, b->center.y + sn * lx + cs * ly);
    }
    path.addPolygon(poly);
    path.closeSubpath();
  } else if (const auto* h = std::get_if<HalfPlane>(&region)) {
    // world y grows with QRectF's top → bottom here: top() is the smallest y
    const QRectF bounds = bounds_in.normalized();
    const double y = std::clamp(h->y, bounds.top(), bounds.bottom());
    if (h->below) path.addRect(QRectF(QPointF(bounds.left(), bounds.top()), QPointF(bounds.right(), y)));
    else path.addRect(QRectF(QPointF(bounds.left(), y), QPointF(bounds.right(), bounds.bottom())));
  } else if (const auto* p = std::get_if<Polygon>(&region)) {
    QPolygonF poly;
    for (Vec2 v : p->vertices) poly << QPointF(v.x, v.y);
    path.addPolygon(poly);
    path.closeSubpath();
    path.setFillRule(Qt::OddEvenFill);  // the even-odd rule of Polygon::contains
  }
  return path;
}

}  // namespace automode::views
