#include "views/arena_painter.h"

#include <QFontMetricsF>
#include <QPainterPath>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/rm1/rm1_io.h"
#include "simulation/epuck_geometry.h"
#include "views/objective_regions.h"
#include "views/region_path.h"
#include "views/state_colours.h"

namespace automode::views {

namespace {

const QColor kBackground(226, 229, 233);
const QColor kWall(60, 60, 64);
const QColor kObstacle(96, 86, 120);
const QColor kSun(250, 200, 20);

constexpr double kMinRobotPixels = 3.0;  // radius below which robots would vanish when zoomed out
constexpr double kLegendRow = 18, kLegendSwatch = 12, kLegendPad = 6;

QColor grey(double luminance) {
  const int v = std::clamp(static_cast<int>(std::lround(luminance * 255)), 0, 255);
  return QColor(v, v, v);
}

QPen cosmetic(QColor colour, double width, Qt::PenStyle style = Qt::SolidLine) {
  QPen pen(colour, width, style);
  pen.setCosmetic(true);
  return pen;
}

QPainterPath box_path(const OrientedBox& box) { return region_path(box); }

QColor role_colour(RegionRole role) {
  switch (role) {
    case RegionRole::Target: return QColor(0, 170, 90);
    case RegionRole::Source: return QColor(230, 120, 0);
    case RegionRole::Nest: return QColor(30, 110, 230);
    case RegionRole::Forbidden: return QColor(220, 30, 40);
    case RegionRole::Domain: return QColor(140, 60, 200);
    case RegionRole::Perimeter: return QColor(0, 170, 200);
  }
  return Qt::magenta;
}

// with the arena as the painter's clip path
void paint_regions(QPainter& p, const World& world, const QRectF& bounds) {
  for (const ObjectiveRegion& r : objective_regions(world.task.objective.definition.get())) {
    const QColor c = role_colour(r.role);
    if (r.role == RegionRole::Perimeter) {
      // the band |r_i − r| ≤ tolerance as a wide translucent stroke, its centre line dashed
      const QPainterPath circle = region_path(r.shape);
      QColor band = c;
      band.setAlpha(70);
      p.strokePath(circle, QPen(band, std::max(2 * r.band, 1e-4)));
      p.strokePath(circle, cosmetic(c, 1.5, Qt::DashLine));
      continue;
    }
    const QPainterPath path = region_path(r.shape, bounds);
    QColor fill = c;
    fill.setAlpha(r.role == RegionRole::Domain ? 0 : 45);
    p.fillPath(path, fill);
    p.strokePath(path, cosmetic(c, 2.0, r.role == RegionRole::Domain ? Qt::DotLine : Qt::DashLine));
  }
}

void paint_sun(QPainter& p, QPointF centre, double radius) {
  p.setPen(cosmetic(QColor(180, 130, 0), 1.5));
  for (int k = 0; k < 8; ++k) {
    const double a = k * std::numbers::pi / 4;
    const QPointF u(std::cos(a), std::sin(a));
    p.drawLine(centre + u * radius * 1.3, centre + u * radius * 1.9);
  }
  p.setBrush(kSun);
  p.drawEllipse(centre, radius, radius);
}

}  // namespace

double world_half_extent(const World& world) {
  double extent = world.geometry.arena().circumradius() + world.task.arena.wall_thickness_m;
  for (const StaticBox& b : world.geometry.boxes()) {
    const double reach = std::hypot(b.box.size.x, b.box.size.y) / 2;
    extent = std::max({extent, std::fabs(b.box.center.x) + reach, std::fabs(b.box.center.y) + reach});
  }
  for (const LightSource& l : world.task.lights) extent = std::max({extent, std::fabs(l.x) + 0.1, std::fabs(l.y) + 0.1});
  return extent + 0.04;
}

void paint_world(QPainter& p, const ArenaTransform& t, const World& world, bool show_regions) {
  p.save();
  p.fillRect(t.viewport(), kBackground);
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setTransform(t.toQTransform(), true);
  const QPainterPath arena = arena_path(world.geometry.arena());
  const QRectF bounds = arena.boundingRect().adjusted(-0.1, -0.1, 0.1, 0.1);
  p.fillPath(arena, grey(world.task.floor_base));
  // patches and regions are clipped to the arena; the walls then cover the clip's hard edge
  p.save();
  p.setClipPath(arena, Qt::IntersectClip);
  // later patches cover earlier ones
  for (const FloorPatch& patch : world.task.patches) p.fillPath(region_path(patch.shape, bounds), grey(patch.luminance()));
  if (show_regions) paint_regions(p, world, bounds);
  p.restore();
  for (const StaticBox& b : world.geometry.boxes()) {
    const QPainterPath path = box_path(b.box);
    p.fillPath(path, b.is_wall ? kWall : kObstacle);
    if (!b.is_wall) p.strokePath(path, cosmetic(kObstacle.darker(150), 1.0));
  }
  p.restore();
  // the sun marks are drawn in pixels, so they keep a readable size at any zoom
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const double r = std::clamp(t.toPixels(0.04), 5.0, 14.0);
  for (const LightSource& l : world.task.lights) paint_sun(p, t.toPixel({l.x, l.y}), r);
  p.restore();
}

void paint_robots(QPainter& p, const ArenaTransform& t, const ArenaSnapshot& s, const ArenaOverlays& overlays,
                  std::span<const QPolygonF> trails) {
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setTransform(t.toQTransform(), true);
  const double scale = t.scale();
  const double radius = std::max(epuck::kRadius, kMinRobotPixels / scale);
  const int n = static_cast<int>(s.robots.size());

  if (overlays.trails) {
    p.setBrush(Qt::NoBrush);
    for (size_t i = 0; i < trails.size(); ++i) {
      QColor c = i < s.robots.size() ? state_colour(s.robots[i].state) : QColor(60, 60, 60);
      c.setAlpha(150);
      p.setPen(cosmetic(c, 1.0));  // width 1: the raster engine's fast cosmetic stroker (thicker costs ~50x)
      p.drawPolyline(trails[i]);
    }
  }
  if (overlays.rab_links) {
    p.setPen(cosmetic(QColor(20, 90, 200, 130), 1.0));
    for (const RobotSnapshot& r : s.robots)
      for (const RabLink& l : r.links)
        if (l.sender >= 0 && l.sender < n) {
          const Pose& o = s.robots[static_cast<size_t>(l.sender)].pose;
          p.drawLine(QPointF(r.pose.x, r.pose.y), QPointF(o.x, o.y));
        }
  }
  if (overlays.proximity_rays) {
    p.setPen(cosmetic(QColor(220, 30, 30, 220), 1.0));
    for (const RobotSnapshot& r : s.robots)
      for (int k = 0; k < 8; ++k) {
        const double reading = std::clamp(r.proximity[static_cast<size_t>(k)], 0.0, 1.0);
        if (reading <= 0.01) continue;
        const Vec2 u = unit(r.pose.theta + kSensorAngles[static_cast<size_t>(k)]);
        const Vec2 a = Vec2{r.pose.x, r.pose.y} + u * epuck::kProxRingRadius;
        const Vec2 b = a + u * (epuck::kProxRayLength * reading);
        p.drawLine(QPointF(a.x, a.y), QPointF(b.x, b.y));
      }
  }
  for (const RobotSnapshot& r : s.robots) {
    const QColor fill = state_colour(r.state);
    const QPointF c(r.pose.x, r.pose.y);
    p.setPen(cosmetic(QColor(25, 25, 25), 1.0));
    p.setBrush(fill);
    p.drawEllipse(c, radius, radius);
    // heading line: light on dark fills, dark on light ones
    p.setPen(cosmetic(fill.lightnessF() < 0.45 ? QColor(245, 245, 245) : QColor(20, 20, 20), 1.6));
    p.drawLine(c, c + QPointF(std::cos(r.pose.theta), std::sin(r.pose.theta)) * radius);
  }
  p.restore();

  // robot ids once the discs are large enough to hold them
  if (radius * scale >= 12) {
    p.save();
    QFont f = p.font();
    f.setPixelSize(static_cast<int>(radius * scale * 0.7));
    p.setFont(f);
    for (int i = 0; i < n; ++i) {
      const Pose& pose = s.robots[static_cast<size_t>(i)].pose;
      const QPointF c = t.toPixel({pose.x, pose.y});
      const QPointF back = c - QPointF(std::cos(pose.theta), -std::sin(pose.theta)) * (radius * scale * 0.45);
      const QColor fill = state_colour(s.robots[static_cast<size_t>(i)].state);
      p.setPen(fill.lightnessF() < 0.45 ? Qt::white : Qt::black);
      const double h = radius * scale;
      p.drawText(QRectF(back.x() - h, back.y() - h / 2, 2 * h, h), Qt::AlignCenter, QString::number(i + 1));
    }
    p.restore();
  }
}

QColor selected_robot_colour() { return QColor(255, 0, 200); }

namespace {
// radius of a robot's disc as paint_robots draws it, in pixels
double drawn_radius_px(const ArenaTransform& t) { return std::max(epuck::kRadius * t.scale(), kMinRobotPixels); }
}  // namespace

void paint_selection_ring(QPainter& p, const ArenaTransform& t, const ArenaSnapshot& s, int robot) {
  if (robot < 0 || robot >= static_cast<int>(s.robots.size())) return;
  const Pose& pose = s.robots[static_cast<size_t>(robot)].pose;
  const QPointF c = t.toPixel({pose.x, pose.y});
  const double r = drawn_radius_px(t) + 5;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  p.setBrush(Qt::NoBrush);
  p.setPen(QPen(QColor(255, 255, 255, 220), 5));  // a light halo under the ring: visible on dark floors too
  p.drawEllipse(c, r, r);
  p.setPen(QPen(selected_robot_colour(), 3));
  p.drawEllipse(c, r, r);
  p.restore();
}

int robot_at(const ArenaTransform& t, const ArenaSnapshot& s, QPointF pixel) {
  const double reach = drawn_radius_px(t) + 4;  // a little slack: small discs are hard to hit
  int best = -1;
  double best_d = reach;
  for (int i = 0; i < static_cast<int>(s.robots.size()); ++i) {
    const Pose& pose = s.robots[static_cast<size_t>(i)].pose;
    const QPointF d = t.toPixel({pose.x, pose.y}) - pixel;
    const double dist = std::hypot(d.x(), d.y());
    if (dist <= best_d) {
      best = i;
      best_d = dist;
    }
  }
  return best;
}

void paint_arena(QPainter& p, const ArenaTransform& t, const World* world, const ArenaSnapshot* snapshot,
                 const ArenaOverlays& overlays, std::span<const QPolygonF> trails) {
  if (world) paint_world(p, t, *world, overlays.region);
  else p.fillRect(t.viewport(), kBackground);
  if (snapshot) paint_robots(p, t, *snapshot, overlays, trails);
}

void paint_snapshot_caption(QPainter& p, const QRectF& area, const ArenaSnapshot& s) {
  const QString text = QStringLiteral("t = %1 s   tick %2/%3   F = %4   seed %5")
                           .arg(s.time_s, 0, 'f', 1)
                           .arg(s.tick)
                           .arg(s.total_ticks)
                           .arg(s.objective, 0, 'g', 6)
                           .arg(s.seed);
  p.save();
  const QFontMetricsF fm(p.font());
  QRectF box(0, 0, fm.horizontalAdvance(text) + 2 * kLegendPad, fm.height() + kLegendPad);
  box.moveBottomRight(area.bottomRight() + QPointF(-kLegendPad, -kLegendPad));  // the legend holds the top left
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 200));
  p.drawRoundedRect(box, 4, 4);
  p.setPen(QColor(20, 20, 20));
  p.drawText(box, Qt::AlignCenter, text);
  p.restore();
}

QRectF state_legend_swatch(QPointF top_left, int row) {
  return QRectF(top_left.x() + kLegendPad, top_left.y() + kLegendPad + row * kLegendRow + (kLegendRow - kLegendSwatch) / 2,
                kLegendSwatch, kLegendSwatch);
}

QRectF paint_state_legend(QPainter& p, QPointF top_left, const QStringList& labels) {
  if (labels.isEmpty()) return {};
  p.save();
  const QFontMetricsF fm(p.font());
  double text_w = 0;
  for (const QString& l : labels) text_w = std::max(text_w, fm.horizontalAdvance(l));
  const QRectF box(top_left, QSizeF(3 * kLegendPad + kLegendSwatch + text_w + kLegendPad,
                                    2 * kLegendPad + labels.size() * kLegendRow));
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(255, 255, 255, 215));
  p.drawRoundedRect(box, 4, 4);
  for (int i = 0; i < labels.size(); ++i) {
    const QRectF sw = state_legend_swatch(top_left, i);
    p.setPen(QColor(25, 25, 25));
    p.setBrush(state_colour(i));
    p.drawRect(sw);
    p.setPen(QColor(20, 20, 20));
    p.drawText(QRectF(sw.right() + kLegendPad, top_left.y() + kLegendPad + i * kLegendRow, text_w + kLegendPad, kLegendRow),
               Qt::AlignVCenter | Qt::AlignLeft, labels[i]);
  }
  p.restore();
  return box;
}

}  // namespace automode::views
