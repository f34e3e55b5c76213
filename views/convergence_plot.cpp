#include "views/convergence_plot.h"

#include <QFontMetricsF>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

#include "views/axis_ticks.h"
#include "views/plot_frame.h"

namespace automode::views {

namespace {
const QColor kBest(0, 114, 178), kElite(213, 94, 0);
}

void paint_convergence(QPainter& p, const QRectF& area, const ConvergenceData& d) {
  double y_lo = INFINITY, y_hi = -INFINITY, x_hi = d.budget;
  for (const auto* series : {&d.best, &d.elites})
    for (const QPointF& q : *series) {
      if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
      y_lo = std::min(y_lo, q.y());
      y_hi = std::max(y_hi, q.y());
      x_hi = std::max(x_hi, q.x());
    }
  if (!(y_lo <= y_hi)) y_lo = 0, y_hi = 1;
  if (!(x_hi > 0)) x_hi = 1;
  const AxisTicks xt = nice_ticks(0, x_hi, 5);
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const QString y_label = d.lower_is_better ? QObject::tr("estimated F (lower is better)") : QObject::tr("estimated F");
  const QFontMetricsF fm(p.font());
  // a strip at the top for the legend, so no point hides under it
  const PlotFrame frame(p, area, nice_ticks(y_lo, y_hi, 4), d.title, y_label, 2, fm.height() + 6);
  frame.paint(p);
  const QRectF plot = frame.plot();
  auto px = [&](double x) { return plot.left() + (x - xt.lo) / (xt.hi - xt.lo) * plot.width(); };
  p.setPen(QColor(40, 40, 40));
  for (double v : xt.values) {
    const double x = px(v);
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4));
    const QString label = tick_label(v, xt.step);
    const double w = fm.horizontalAdvance(label) + 2;
    const double left = std::clamp(x - w / 2, area.left(), area.right() - w);  // the last label stays inside
    p.drawText(QRectF(left, plot.bottom() + 5, w, fm.height()), Qt::AlignHCenter | Qt::AlignTop, label);
  }
  p.drawText(QRectF(plot.left(), plot.bottom() + 5 + fm.height(), plot.width(), fm.height()), Qt::AlignCenter,
             QObject::tr("simulations used"));

  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  // the best's estimate holds until the next one: a step line
  QPolygonF line;
  for (const QPointF& q : d.best) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
    const QPointF at(px(q.x()), frame.yToPixel(q.y()));
    if (!line.isEmpty()) line << QPointF(at.x(), line.back().y());
    line << at;
  }
  p.setPen(QPen(kBest, 1.8));
  p.drawPolyline(line);
  p.setPen(QPen(kElite.darker(130), 1));
  p.setBrush(kElite);
  for (const QPointF& q : d.elites)
    if (std::isfinite(q.x()) && std::isfinite(q.y())) p.drawEllipse(QPointF(px(q.x()), frame.yToPixel(q.y())), 3, 3);
  p.setClipping(false);
  // the legend, top left inside the plot
  const double lx = plot.left() + 6, ly = plot.top() + 4;
  p.setPen(QPen(kBest, 1.8));
  p.drawLine(QPointF(lx, ly + fm.height() / 2), QPointF(lx + 14, ly + fm.height() / 2));
  p.setPen(QColor(40, 40, 40));
  const QString best_text = QObject::tr("best so far");
  p.drawText(QPointF(lx + 18, ly + fm.ascent()), best_text);
  const double ex = lx + 18 + fm.horizontalAdvance(best_text) + 12;
  p.setPen(QPen(kElite.darker(130), 1));
  p.setBrush(kElite);
  p.drawEllipse(QPointF(ex + 3, ly + fm.height() / 2), 3, 3);
  p.setPen(QColor(40, 40, 40));
  p.drawText(QPointF(ex + 10, ly + fm.ascent()), QObject::tr("elites of each iteration"));
  p.restore();
}

ConvergencePlot::ConvergencePlot(QWidget* parent) : QWidget(parent) {}

void ConvergencePlot::setData(ConvergenceData data) {
  data_ = std::move(data);
  update();
}

void ConvergencePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  paint_convergence(p, QRectF(rect()), data_);
}

}  // namespace automode::views
