#include "views/fsm_live_overlay.h"

#include <QFontMetricsF>
#include <QPainter>
#include <algorithm>

#include "views/arena_painter.h"
#include "views/fsm_canvas.h"
#include "views/fsm_document.h"
#include "views/state_colours.h"

namespace automode::views {

namespace {
const QColor kFlash(255, 190, 0);
constexpr double kBadgeHeight = 18;
constexpr double kHaloGap = 7;  // beyond the initial state's second ring (5 px)

int count_of(const FsmLiveState& s, int state) {
  return state >= 0 && state < static_cast<int>(s.counts.size()) ? s.counts[static_cast<size_t>(state)] : 0;
}
double share_of(const FsmLiveState& s, int state) {
  return s.robots > 0 ? static_cast<double>(count_of(s, state)) / s.robots : 0;
}
}  // namespace

FsmLiveGeometry live_geometry(const FsmCanvas& canvas) {
  FsmLiveGeometry g;
  const FsmDocument& doc = *canvas.document();
  const Pfsm& fsm = doc.fsm();
  const int n = static_cast<int>(fsm.states.size());
  g.nodes.reserve(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const QSizeF size = canvas.nodeSize(i);
    g.nodes.emplace_back(doc.position(i) - QPointF(size.width() / 2, size.height() / 2), size);
  }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < static_cast<int>(fsm.states[static_cast<size_t>(i)].edges.size()); ++j) {
      QPainterPath path = canvas.edgePath(i, j);
      if (!path.isEmpty()) g.edges.push_back({i, fsm.states[static_cast<size_t>(i)].edges[static_cast<size_t>(j)].target, std::move(path)});
    }
  return g;
}

QRectF live_count_badge(const QRectF& node) {
  // over the node's top-right shoulder, clear of the label in the middle
  return QRectF(node.right() - 0.22 * node.width() - kBadgeHeight / 2, node.top() - kBadgeHeight / 2 + 2,
                std::max(26.0, kBadgeHeight), kBadgeHeight);
}

double live_halo_width(double share) { return share <= 0 ? 0 : 3 + 9 * std::clamp(share, 0.0, 1.0); }

void paint_fsm_live_underlay(QPainter& p, const FsmLiveState& s, const FsmLiveGeometry& g) {
  if (!s.active()) return;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  // flashes: a wide glow along each edge just taken, fading with its strength
  for (const FsmLiveState::Flash& f : s.flashes) {
    const double k = std::clamp(f.strength, 0.0, 1.0);
    if (k <= 0) continue;
    QColor c = kFlash;
    c.setAlphaF(0.35 + 0.6 * k);
    const QPen pen(c, 4 + 6 * k, Qt::SolidLine, Qt::RoundCap);
    for (const FsmLiveGeometry::Edge& e : g.edges)
      if (e.from == f.from && e.to == f.to) p.strokePath(e.path, pen);
  }
  // the tint: a halo in the state's colour, wider and more opaque the larger the state's share
  for (int i = 0; i < static_cast<int>(g.nodes.size()); ++i) {
    const double w = live_halo_width(share_of(s, i));
    if (w <= 0) continue;
    QColor c = state_colour(i);
    c.setAlphaF(0.3 + 0.6 * share_of(s, i));
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(c, w));
    const double out = kHaloGap + w / 2;
    p.drawEllipse(g.nodes[static_cast<size_t>(i)].adjusted(-out, -out, out, out));
  }
  p.restore();
}

void paint_fsm_live_overlay(QPainter& p, const FsmLiveState& s, const FsmLiveGeometry& g) {
  if (!s.active()) return;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const int n = static_cast<int>(g.nodes.size());
  QFont bold = p.font();
  bold.setBold(true);
  bold.setPointSizeF(std::max(7.0, bold.pointSizeF() * 0.9));
  const QFontMetricsF metrics(bold);
  for (int i = 0; i < n; ++i) {
    const QRectF node = g.nodes[static_cast<size_t>(i)];
    const int count = count_of(s, i);
    if (i == s.selected_state) {
      const double out = kHaloGap + live_halo_width(share_of(s, i)) + 4;
      p.setBrush(Qt::NoBrush);
      p.setPen(QPen(selected_robot_colour(), 3));
      p.drawEllipse(node.adjusted(-out, -out, out, out));
    }
    // the badge: how many robots are in the state now
    const QString text = QString::number(count);
    QRectF badge = live_count_badge(node);
    badge.setWidth(std::max(badge.width(), metrics.horizontalAdvance(text) + 10));
    p.setPen(QPen(count > 0 ? QColor(30, 30, 30) : QColor(150, 150, 150), 1.2));
    p.setBrush(count > 0 ? QColor(255, 255, 255) : QColor(240, 240, 240));
    p.drawRoundedRect(badge, kBadgeHeight / 2, kBadgeHeight / 2);
    p.setFont(bold);
    p.setPen(count > 0 ? QColor(20, 20, 20) : QColor(140, 140, 140));
    p.drawText(badge, Qt::AlignCenter, text);
  }
  // which robot the ring is for, above its state
  if (s.selected_state >= 0 && s.selected_state < n && s.selected_robot >= 0) {
    const QRectF node = g.nodes[static_cast<size_t>(s.selected_state)];
    const QString text = QObject::tr("robot %1").arg(s.selected_robot + 1);
    QRectF box(0, 0, metrics.horizontalAdvance(text) + 10, kBadgeHeight);
    box.moveCenter(QPointF(node.center().x() - 0.15 * node.width(), node.top() - kHaloGap - 14));
    p.setPen(Qt::NoPen);
    p.setBrush(selected_robot_colour());
    p.drawRoundedRect(box, 4, 4);
    p.setFont(bold);
    p.setPen(Qt::white);
    p.drawText(box, Qt::AlignCenter, text);
  }
  p.restore();
}

}  // namespace automode::views
