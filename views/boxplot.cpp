#include "views/boxplot.h"

#include <QFontMetricsF>
#include <QPaintEvent>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

#include "views/plot_frame.h"

namespace automode::views {

namespace {

constexpr double kWideUnits = 1.0, kNarrowUnits = 0.5;  // box widths in layout units
constexpr double kGapInGroup = 0.12, kGapBetweenGroups = 0.7;

double units(const BoxSeries& s) { return s.width == BoxWidth::Wide ? kWideUnits : kNarrowUnits; }

bool finite_stats(const BoxStats& s) { return s.n > 0 && std::isfinite(s.lower_hinge) && std::isfinite(s.upper_hinge); }

void paint_box(QPainter& p, const PlotFrame& f, const BoxSeries& s, double centre, double half_w, bool notches) {
  const BoxStats& b = s.stats;
  if (b.n == 0) return;
  auto y = [&](double v) { return f.yToPixel(std::clamp(v, f.y().lo, f.y().hi)); };
  const QColor line(30, 30, 30);
  // whiskers (dashed, as R's lty 2) and their staples
  p.setPen(QPen(line, 1, Qt::DashLine));
  p.drawLine(QPointF(centre, y(b.lower_hinge)), QPointF(centre, y(b.lower_whisker)));
  p.drawLine(QPointF(centre, y(b.upper_hinge)), QPointF(centre, y(b.upper_whisker)));
  p.setPen(QPen(line, 1));
  p.drawLine(QPointF(centre - half_w / 2, y(b.lower_whisker)), QPointF(centre + half_w / 2, y(b.lower_whisker)));
  p.drawLine(QPointF(centre - half_w / 2, y(b.upper_whisker)), QPointF(centre + half_w / 2, y(b.upper_whisker)));
  QColor fill = s.colour;
  fill.setAlpha(s.width == BoxWidth::Wide ? 110 : 190);
  p.setBrush(fill);
  const double l = centre - half_w, r = centre + half_w;
  double median_half = half_w;
  if (notches) {
    // R's bxp notch polygon, notch.frac 0.5; a notch may reach beyond a hinge
    median_half = half_w / 2;
    const QPolygonF poly{QPointF(l, y(b.lower_hinge)), QPointF(r, y(b.lower_hinge)),     QPointF(r, y(b.notch_low)),
                         QPointF(centre + median_half, y(b.median)),                        QPointF(r, y(b.notch_high)),
                         QPointF(r, y(b.upper_hinge)), QPointF(l, y(b.upper_hinge)),     QPointF(l, y(b.notch_high)),
                         QPointF(centre - median_half, y(b.median)),                        QPointF(l, y(b.notch_low))};
    p.drawPolygon(poly);
  } else {
    p.drawRect(QRectF(QPointF(l, y(b.upper_hinge)), QPointF(r, y(b.lower_hinge))));
  }
  p.setPen(QPen(line, 2.5));
  p.drawLine(QPointF(centre - median_half, y(b.median)), QPointF(centre + median_half, y(b.median)));
  p.setPen(QPen(line, 1));
  p.setBrush(Qt::NoBrush);
  for (double o : b.outliers)
    if (std::isfinite(o)) p.drawEllipse(QPointF(centre, y(o)), 3, 3);
}

void paint_failures(QPainter& p, const PlotFrame& f, const BoxSeries& s, double centre, double half_w) {
  if (s.failures <= 0) return;
  p.setPen(QPen(QColor(200, 20, 20), 1.5));
  const double top = f.plot().top() + 8, arm = 3.5;
  const int k = s.failures;
  for (int i = 0; i < k; ++i) {
    const double x = k == 1 ? centre : centre - half_w + 2 * half_w * i / (k - 1);
    p.drawLine(QPointF(x - arm, top - arm), QPointF(x + arm, top + arm));
    p.drawLine(QPointF(x - arm, top + arm), QPointF(x + arm, top - arm));
  }
}

}  // namespace

BoxSeries box_series(QString label, std::vector<double> values, BoxWidth width, QColor colour) {
  BoxSeries s;
  s.label = std::move(label);
  s.stats = box_stats(std::move(values));
  s.width = width;
  s.colour = colour;
  return s;
}

void paint_boxplots(QPainter& p, const QRectF& area, const std::vector<BoxSeries>& series, const BoxplotOptions& o) {
  double lo = INFINITY, hi = -INFINITY;
  for (const BoxSeries& s : series) {
    if (!finite_stats(s.stats)) continue;
    std::vector<double> shown = s.stats.outliers;
    shown.insert(shown.end(), {s.stats.lower_whisker, s.stats.upper_whisker});
    if (o.notches) shown.insert(shown.end(), {s.stats.notch_low, s.stats.notch_high});
    for (double v : shown)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  bool failures = false;
  for (const BoxSeries& s : series) failures = failures || s.failures > 0;
  if (o.y_min) lo = *o.y_min;
  if (o.y_max) hi = *o.y_max;
  AxisTicks ticks = nice_ticks(lo, hi, 5);
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const PlotFrame frame(p, area, ticks, o.title, o.y_label, 1, failures ? 16 : 0);  // a strip for the X marks
  frame.paint(p);
  const QRectF plot = frame.plot();

  // groups: runs of consecutive series with the same label
  std::vector<std::pair<size_t, size_t>> groups;
  for (size_t i = 0; i < series.size(); ++i)
    if (groups.empty() || series[i].label != series[groups.back().first].label) groups.push_back({i, i + 1});
    else groups.back().second = i + 1;
  double total = kGapBetweenGroups * static_cast<double>(groups.size());
  for (auto [a, b] : groups) {
    for (size_t i = a; i < b; ++i) total += units(series[i]);
    total += kGapInGroup * static_cast<double>(b - a - 1);
  }
  const double px = total > 0 ? plot.width() / total : 0;
  double x = plot.left() + kGapBetweenGroups / 2 * px;
  const QFontMetricsF fm(p.font());
  bool any_failures = false;
  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  std::vector<std::pair<QRectF, QString>> labels;
  for (auto [a, b] : groups) {
    const double group_left = x;
    for (size_t i = a; i < b; ++i) {
      const double w = units(series[i]) * px;
      paint_box(p, frame, series[i], x + w / 2, w / 2 * 0.9, o.notches);
      paint_failures(p, frame, series[i], x + w / 2, w / 2 * 0.9);
      any_failures = any_failures || series[i].failures > 0;
      x += w + (i + 1 < b ? kGapInGroup * px : 0);
    }
    labels.push_back({QRectF(group_left - kGapBetweenGroups / 2 * px, plot.bottom() + 4,
                             x - group_left + kGapBetweenGroups * px, fm.height()),
                      series[a].label});
    x += kGapBetweenGroups * px;
  }
  p.setClipping(false);
  p.setPen(QColor(40, 40, 40));
  for (const auto& [rect, text] : labels)
    p.drawText(rect, Qt::AlignHCenter | Qt::AlignTop, fm.elidedText(text, Qt::ElideRight, rect.width()));
  if (any_failures) {
    int count = 0;
    for (const BoxSeries& s : series) count += std::max(s.failures, 0);
    p.setPen(QColor(200, 20, 20));
    p.drawText(plot.adjusted(4, 17, -4, 0), Qt::AlignRight | Qt::AlignTop,
               QStringLiteral("X major failure (%1)").arg(count));
  }
  p.restore();
}

ScoreBoxplot::ScoreBoxplot(QWidget* parent) : QWidget(parent) {}

void ScoreBoxplot::setScores(std::vector<double> scores) {
  series_.clear();
  series_.push_back(box_series(label_, std::move(scores)));
  update();
}

void ScoreBoxplot::setSeries(std::vector<BoxSeries> series) {
  series_ = std::move(series);
  update();
}

void ScoreBoxplot::setLabel(QString label) {
  label_ = std::move(label);
  if (series_.size() == 1) series_[0].label = label_;
  update();
}

void ScoreBoxplot::setOptions(BoxplotOptions options) {
  options_ = std::move(options);
  update();
}

void ScoreBoxplot::paintEvent(QPaintEvent*) {
  QPainter p(this);
  paint_boxplots(p, QRectF(rect()), series_, options_);
}

}  // namespace automode::views
