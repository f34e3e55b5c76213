#include "views/series_plot.h"

#include <QFontMetricsF>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

#include "views/axis_ticks.h"
#include "views/plot_frame.h"

namespace automode::views {

void paint_series_plot(QPainter& p, const QRectF& area, std::span<const QPointF> points, const SeriesPlotOptions& o) {
  double y_lo = 0, y_hi = 0, x_hi = o.duration_s;
  bool any = false;
  for (const QPointF& q : points) {
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
    y_lo = std::min(y_lo, q.y());
    y_hi = std::max(y_hi, q.y());
    if (o.duration_s <= 0) x_hi = std::max(x_hi, q.x());
    any = true;
  }
  if (!any || y_hi <= y_lo) y_hi = y_lo + 1;
  if (o.y_min) y_lo = *o.y_min;
  if (o.y_max) y_hi = *o.y_max;
  if (!(x_hi > 0)) x_hi = 1;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const PlotFrame frame(p, area, nice_ticks(y_lo, y_hi, 5), o.title, o.y_label, o.x_label.isEmpty() ? 1 : 2);
  frame.paint(p);
  const QRectF plot = frame.plot();
  const QFontMetricsF fm(p.font());
  // every tick marked, every k-th labelled: as many labels as fit side by side in a narrow plot
  const AxisTicks xt = nice_ticks(0, x_hi, 6);
  double widest = 0;
  for (double v : xt.values) widest = std::max(widest, fm.horizontalAdvance(tick_label(v, xt.step)));
  const int n = static_cast<int>(xt.values.size());
  int every = 1;
  // a divisor of the tick count, so the last tick (the run's end) keeps its label
  while (every < n - 1 && (((n - 1) % every) != 0 || ((n - 1) / every + 1) * (widest + 8) > plot.width() + widest))
    ++every;
  auto px = [&](double t) { return plot.left() + (t - xt.lo) / (xt.hi - xt.lo) * plot.width(); };

  // x ticks and labels
  p.setPen(QColor(40, 40, 40));
  for (int i = 0; i < n; ++i) {
    const double x = px(xt.values[i]);
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + (i % every == 0 ? 4 : 2)));
    if (i % every == 0)
      p.drawText(QRectF(x - 40, plot.bottom() + 5, 80, fm.height()), Qt::AlignHCenter | Qt::AlignTop,
                 tick_label(xt.values[i], xt.step));
  }
  if (!o.x_label.isEmpty())
    p.drawText(QRectF(plot.left(), plot.bottom() + 5 + fm.height(), plot.width(), fm.height()), Qt::AlignCenter,
               o.x_label);

  QPolygonF line;
  line.reserve(static_cast<qsizetype>(points.size()));
  int marked = -1;  // index into `points` of the point marked with its value
  for (size_t i = 0; i < points.size(); ++i) {
    const QPointF& q = points[i];
    if (!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
    line << QPointF(px(q.x()), frame.yToPixel(q.y()));
    if (!o.cursor_s || q.x() <= *o.cursor_s + 1e-9) marked = static_cast<int>(i);
  }
  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  if (o.cursor_s && std::isfinite(*o.cursor_s)) {
    const double x = px(*o.cursor_s);
    p.setPen(QPen(QColor(200, 60, 40), 1.2, Qt::DashLine));
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
  }
  p.setPen(QPen(o.colour, 1.8));
  p.drawPolyline(line);
  std::optional<QPointF> at;  // (t, F) marked with its value
  if (o.cursor_s && o.cursor_value && std::isfinite(*o.cursor_value)) at = QPointF(*o.cursor_s, *o.cursor_value);
  else if (marked >= 0) at = points[marked];
  if (at) {
    const QPointF mark(px(at->x()), frame.yToPixel(at->y()));
    p.setBrush(o.colour);
    p.drawEllipse(mark, 3, 3);
    const QString value = QString::number(at->y(), 'g', 6);
    const double w = fm.horizontalAdvance(value) + 6;
    const double tx = std::clamp(mark.x() - w - 4, plot.left() + 2, plot.right() - w - 2);
    const double ty = std::clamp(mark.y() - fm.height() - 4, plot.top() + 2, plot.bottom() - fm.height() - 2);
    p.setPen(QColor(20, 20, 20));
    p.drawText(QRectF(tx, ty, w, fm.height()), Qt::AlignCenter, value);
  }
  p.restore();
}

ObjectivePlot::ObjectivePlot(QWidget* parent) : QWidget(parent) {}

void ObjectivePlot::clear() {
  series_.clear();
  update();
}

void ObjectivePlot::append(double t, double value) {
  if (!series_.empty() && t < series_.back().x()) series_.clear();
  series_.emplace_back(t, value);
  update();
}

void ObjectivePlot::setSeries(std::vector<QPointF> series) {
  series_ = std::move(series);
  update();
}

void ObjectivePlot::setDuration(double seconds) {
  options_.duration_s = seconds > 0 && std::isfinite(seconds) ? seconds : 0;
  update();
}

void ObjectivePlot::setOptions(SeriesPlotOptions options) {
  options_ = std::move(options);
  update();
}

void ObjectivePlot::setCursorTime(std::optional<double> seconds, double value) {
  const std::optional<double> v = seconds && std::isfinite(value) ? std::optional<double>(value) : std::nullopt;
  if (options_.cursor_s == seconds && options_.cursor_value == v) return;
  options_.cursor_s = seconds;
  options_.cursor_value = v;
  update();
}

void ObjectivePlot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  paint_series_plot(p, QRectF(rect()), series_, options_);
}

}  // namespace automode::views
