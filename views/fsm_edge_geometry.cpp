#include "views/fsm_edge_geometry.h"

#include <QLineF>

#include <cmath>
#include <map>
#include <utility>

namespace automode::views {

namespace {

constexpr double kArrowLength = 12;
constexpr double kArrowHalfWidth = 5;

// the point where the ray from centre towards `toward` leaves the ellipse of size
QPointF ellipse_border(QPointF centre, QSizeF size, QPointF toward) {
  const QPointF d = toward - centre;
  const double a = size.width() / 2, b = size.height() / 2;
  const double k = std::hypot(d.x() / a, d.y() / b);
  if (k < 1e-9) return centre + QPointF(a, 0);
  return centre + d / k;
}

QPointF unit(QPointF v, QPointF fallback) {
  const double n = std::hypot(v.x(), v.y());
  return n < 1e-9 ? fallback : v / n;
}

// a quadratic's apex lies halfway to its control point
QPointF control_point(QPointF from, QPointF to, double bend) {
  const QPointF dir = unit(to - from, QPointF(1, 0));
  const QPointF left(dir.y(), -dir.x());  // y down: the left of the direction of travel
  return (from + to) / 2 + left * (2 * bend);
}

constexpr double kClearance = 8;  // distance kept from other nodes
constexpr int kClearSteps = 8;    // bends tried on each side

bool hits(QPointF from, QPointF to, double bend, const std::vector<NodeEllipse>& obstacles) {
  const QPointF c = control_point(from, to, bend);
  for (int k = 1; k < 32; ++k) {
    const double t = k / 32.0;
    const QPointF p = (1 - t) * (1 - t) * from + 2 * t * (1 - t) * c + t * t * to;
    for (const NodeEllipse& o : obstacles) {
      const double a = o.size.width() / 2 + kClearance, b = o.size.height() / 2 + kClearance;
      const QPointF d = p - o.centre;
      if ((d.x() / a) * (d.x() / a) + (d.y() / b) * (d.y() / b) < 1) return true;
    }
  }
  return false;
}

}  // namespace

double clear_bend(QPointF from, QPointF to, double bend, const std::vector<NodeEllipse>& obstacles) {
  if (obstacles.empty() || !hits(from, to, bend, obstacles)) return bend;
  const double side = bend < 0 ? -1 : 1;
  for (int k = 1; k <= kClearSteps; ++k)
    for (double s : {side, -side}) {
      const double candidate = bend + s * k * kEdgeBendStep;
      if (!hits(from, to, candidate, obstacles)) return candidate;
    }
  return bend;
}

std::vector<std::vector<double>> edge_bends(const Pfsm& fsm) {
  std::vector<std::vector<double>> bends(fsm.states.size());
  // edges of each ordered pair, in state/edge order
  std::map<std::pair<int, int>, std::vector<std::pair<int, int>>> by_pair;
  for (size_t i = 0; i < fsm.states.size(); ++i) {
    bends[i].assign(fsm.states[i].edges.size(), 0.0);
    for (size_t j = 0; j < fsm.states[i].edges.size(); ++j)
      by_pair[{static_cast<int>(i), fsm.states[i].edges[j].target}].push_back({static_cast<int>(i), static_cast<int>(j)});
  }
  for (const auto& [pair, edges] : by_pair) {
    const bool both_ways = by_pair.count({pair.second, pair.first}) > 0;
    const double n = static_cast<double>(edges.size());
    for (size_t k = 0; k < edges.size(); ++k) {
      const double bend = both_ways ? (k + 1) * kEdgeBendStep : (k - (n - 1) / 2) * kEdgeBendStep;
      const auto [i, j] = edges[k];
      if (i >= 0 && i < static_cast<int>(bends.size()) && j < static_cast<int>(bends[i].size())) bends[i][j] = bend;
    }
  }
  return bends;
}

namespace {

// the quadratic from start to tip through control, with its arrow head and label
EdgeShape quadratic(QPointF start, QPointF control, QPointF tip, QPointF dir) {
  EdgeShape shape;
  shape.path.moveTo(start);
  shape.path.quadTo(control, tip);
  const QPointF back = unit(tip - control, dir);
  const QPointF side(-back.y(), back.x());
  const QPointF base = tip - back * kArrowLength;
  shape.arrow << tip << base + side * kArrowHalfWidth << base - side * kArrowHalfWidth;
  shape.label = 0.25 * start + 0.5 * control + 0.25 * tip;
  return shape;
}

}  // namespace

EdgeShape edge_shape(QPointF from, QSizeF from_size, QPointF to, QSizeF to_size, double bend) {
  const QPointF dir = unit(to - from, QPointF(1, 0));
  const QPointF control = control_point(from, to, bend);
  const QPointF start = ellipse_border(from, from_size, control);
  const QPointF tip = ellipse_border(to, to_size, control);
  return quadratic(start, control, tip, dir);
}

EdgeShape route_shape(const EdgeRoute& route) {
  EdgeShape shape;
  if (route.curve.isEmpty()) return shape;
  shape.path.moveTo(route.curve[0]);
  for (int k = 1; k + 2 < route.curve.size(); k += 3) shape.path.cubicTo(route.curve[k], route.curve[k + 1], route.curve[k + 2]);
  // the arrow from the curve's end to Graphviz's tip (its length is the canvas's: arrowsize 1.2)
  const QPointF base = route.curve.back();
  const QPointF last_control = route.curve[std::max<qsizetype>(0, route.curve.size() - 2)];
  const QPointF forward = unit(route.tip - base, unit(base - last_control, QPointF(1, 0)));
  const QPointF side(-forward.y(), forward.x());
  const QPointF tip = route.tip == base ? base + forward * kArrowLength : route.tip;
  shape.arrow << tip << base + side * kArrowHalfWidth << base - side * kArrowHalfWidth;
  shape.label = route.label;
  return shape;
}

}  // namespace automode::views
