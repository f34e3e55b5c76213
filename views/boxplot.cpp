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
    // R's bxp notch polygon, notch.frac 0.5; a notch may reach beyond a hinge, never beyond a whisker
    const DrawnNotch n = drawn_notch(b);
    median_half = half_w / 2;
    const QPolygonF poly{QPointF(l, y(b.lower_hinge)), QPointF(r, y(b.lower_hinge)),     QPointF(r, y(n.low)),
                         QPointF(centre + median_half, y(b.median)),                        QPointF(r, y(n.high)),
                         QPointF(r, y(b.upper_hinge)), QPointF(l, y(b.upper_hinge)),     QPointF(l, y(n.high)),
                         QPointF(centre - median_half, y(b.median)),                        QPointF(l, y(n.low))};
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

// the raw scores over the box, spread across its width by a fixed low-discrepancy sequence so the
// same data always give the same picture
void paint_points(QPainter& p, const PlotFrame& f, const BoxSeries& s, double centre, double half_w) {
  if (s.points.empty()) return;
  p.setPen(Qt::NoPen);
  p.setBrush(QColor(20, 20, 20, 150));
  const double r = std::clamp(half_w / 12, 1.6, 2.6);
  for (size_t k = 0; k < s.points.size(); ++k) {
    const double v = s.points[k];
    if (!std::isfinite(v)) continue;
    const double u = std::fmod(0.5 + 0.6180339887498949 * static_cast<double>(k), 1.0) - 0.5;  // in [-0.5, 0.5)
    p.drawEllipse(QPointF(centre + u * 1.3 * half_w, f.yToPixel(std::clamp(v, f.y().lo, f.y().hi))), r, r);
  }
}

// the notes under the plot: which boxes' notches were clipped or reach beyond their hinges
QStringList notch_notes(const std::vector<BoxSeries>& series) {
  QStringList clipped, beyond;
  for (const BoxSeries& s : series) {
    if (s.stats.n == 0) continue;
    const DrawnNotch n = drawn_notch(s.stats);
    QStringList& list = n.clipped ? clipped : beyond;
    if ((n.clipped || n.beyond_hinges) && !list.contains(s.label)) list << s.label;
  }
  QStringList notes;
  if (!clipped.isEmpty())
    notes << QObject::tr("notch cut at the whiskers (n too small): %1")
                 .arg(clipped.join(QStringLiteral(", ")));
  if (!beyond.isEmpty())
    notes << QObject::tr("notch beyond the hinges, as R draws it: %1")
                 .arg(beyond.join(QStringLiteral(", ")));
  return notes;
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

DrawnNotch drawn_notch(const BoxStats& b) {
  DrawnNotch n{b.notch_low, b.notch_high};
  if (!(b.n > 0)) return n;
  if (n.low < b.lower_whisker) n.low = b.lower_whisker, n.clipped = true;
  if (n.high > b.upper_whisker) n.high = b.upper_whisker, n.clipped = true;
  n.beyond_hinges = n.low < b.lower_hinge || n.high > b.upper_hinge;
  return n;
}

BoxplotLayout paint_boxplots(QPainter& p, const QRectF& area, const std::vector<BoxSeries>& series, const BoxplotOptions& o) {
  // the axis spans what is drawn as data: whiskers, outliers and points; a notch is clipped to
  // the whiskers, so it never widens the axis
  double lo = INFINITY, hi = -INFINITY;
  for (const BoxSeries& s : series) {
    std::vector<double> shown = s.points;
    if (finite_stats(s.stats)) {
      shown.insert(shown.end(), s.stats.outliers.begin(), s.stats.outliers.end());
      shown.insert(shown.end(), {s.stats.lower_whisker, s.stats.upper_whisker});
    }
    for (double v : shown)
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  bool failures = false;
  for (const BoxSeries& s : series) failures = failures || s.failures > 0;
  if (o.y_min) lo = *o.y_min;
  if (o.y_max) hi = *o.y_max;
  AxisTicks ticks = nice_ticks(lo, hi, 5);
  const QStringList notes = o.notches ? notch_notes(series) : QStringList();
  const QString y_label = o.lower_is_better && !o.y_label.isEmpty()
                              ? o.y_label + QObject::tr(" (lower is better)")
                              : o.y_label;
  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  // a strip for the X marks; one text row for the group labels and one per note
  const PlotFrame frame(p, area, ticks, o.title, y_label, 1 + static_cast<int>(notes.size()), failures ? 16 : 0);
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
      paint_points(p, frame, series[i], x + w / 2, w / 2 * 0.9);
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
  p.setPen(QColor(110, 110, 110));
  for (qsizetype k = 0; k < notes.size(); ++k) {
    const QRectF row(area.left() + 4, plot.bottom() + 4 + fm.height() * static_cast<double>(k + 1), area.width() - 8, fm.height());
    p.drawText(row, Qt::AlignLeft | Qt::AlignTop, fm.elidedText(notes[k], Qt::ElideRight, row.width()));
  }
  if (any_failures) {
    int count = 0;
    for (const BoxSeries& s : series) count += std::max(s.failures, 0);
    p.setPen(QColor(200, 20, 20));
    p.drawText(plot.adjusted(4, 17, -4, 0), Qt::AlignRight | Qt::AlignTop,
               QStringLiteral("X major failure (%1)").arg(count));
  }
  p.restore();
  return {frame, notes, y_label};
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
  notes_ = paint_boxplots(p, QRectF(rect()), series_, options_).notes;
  setToolTip(notes_.join(QStringLiteral("\n")));
}

}  // namespace automode::views
