#include "views/expected_rank_plot.h"

#include <QFontMetricsF>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace automode::views {

namespace {

constexpr double kRowHeight = 34;

QString number(double v, int digits = 4) {
  if (std::isnan(v)) return QStringLiteral("NA");
  if (std::isinf(v)) return v > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
  return QString::number(v, 'g', digits);
}

}  // namespace

ExpectedRankPlot expected_rank_plot(const RankAnalysis& a, double alpha, QString title) {
  ExpectedRankPlot p;
  p.title = title.isEmpty() ? QString::fromStdString(a.environment) : std::move(title);
  for (const std::string& m : a.methods) p.methods.push_back(QString::fromStdString(m));
  p.expected_ranks = a.expected_ranks;
  p.cd_expected_rank = a.cd_expected_rank;
  p.k = a.k;
  p.b = a.b;
  p.statistic = a.statistic;
  p.p_value = a.p_value;
  p.alpha = alpha;
  return p;
}

QSize expected_rank_plot_size(const ExpectedRankPlot& plot) {
  return {640, 130 + static_cast<int>(kRowHeight) * std::max<int>(1, static_cast<int>(plot.methods.size()))};
}

QString expected_rank_caption(const ExpectedRankPlot& p) {
  const QString t = std::isnan(p.statistic) ? QStringLiteral("T undefined") : QStringLiteral("T = ") + number(p.statistic);
  return QStringLiteral("%1, df = %2, p = %3, CD\u0304 = %4 (b = %5, k = %6, \u03b1 = %7)")
      .arg(t)
      .arg(std::max(p.k - 1, 0))
      .arg(std::isnan(p.statistic) ? QStringLiteral("NA") : number(p.p_value, 3))
      .arg(number(p.cd_expected_rank, 3))
      .arg(p.b)
      .arg(p.k)
      .arg(p.alpha);
}

void paint_expected_ranks(QPainter& painter, const QRectF& area, const ExpectedRankPlot& p) {
  painter.save();
  painter.setRenderHint(QPainter::Antialiasing, true);
  painter.fillRect(area, Qt::white);
  const QFontMetricsF fm(painter.font());
  const double text_h = fm.height();
  const size_t n = std::min(p.methods.size(), p.expected_ranks.size());

  // rows best first; NaN ranks (no complete block) go last
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) {
    const double x = p.expected_ranks[a], y = p.expected_ranks[b];
    return !std::isnan(x) && (std::isnan(y) || x < y);
  });
  const bool bars = std::isfinite(p.cd_expected_rank);
  const double half = bars ? p.cd_expected_rank / 2 : 0;

  // the axis covers 1..k and every bar
  const double k = std::max(p.k, 1);
  double lo = 1, hi = std::max(k, 2.0);
  for (size_t j = 0; j < n; ++j)
    if (std::isfinite(p.expected_ranks[j])) {
      lo = std::min(lo, p.expected_ranks[j] - half);
      hi = std::max(hi, p.expected_ranks[j] + half);
    }
  const double pad = 0.04 * (hi - lo);
  lo -= pad;
  hi += pad;

  double label_w = 0;
  for (const QString& m : p.methods) label_w = std::max(label_w, fm.horizontalAdvance(m));
  const double value_w = fm.horizontalAdvance(QStringLiteral("0.0000")) + 12;
  const double top = area.top() + 2 * text_h + 18;
  const QRectF plot(area.left() + label_w + 20, top, area.width() - label_w - 20 - value_w - 12,
                    std::max(1.0, area.bottom() - top - 2 * text_h - 16));
  auto x_of = [&](double r) { return plot.left() + (r - lo) / (hi - lo) * plot.width(); };

  painter.setPen(QColor(20, 20, 20));
  const QFont normal = painter.font();
  QFont bold = normal;
  bold.setBold(true);
  painter.setFont(bold);
  painter.drawText(QRectF(area.left(), area.top() + 4, area.width(), text_h + 2), Qt::AlignHCenter | Qt::AlignTop,
                   QStringLiteral("Expected ranks \u2014 ") + p.title);
  painter.setFont(normal);
  painter.drawText(QRectF(area.left(), area.top() + text_h + 8, area.width(), text_h + 2), Qt::AlignHCenter | Qt::AlignTop,
                   expected_rank_caption(p));

  // integer grid lines and tick labels at 1..k
  painter.setRenderHint(QPainter::Antialiasing, false);
  for (int r = 1; r <= static_cast<int>(k); ++r) {
    const double x = x_of(r);
    painter.setPen(QColor(228, 228, 228));
    painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
    painter.setPen(QColor(40, 40, 40));
    painter.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4));
    painter.drawText(QRectF(x - 30, plot.bottom() + 5, 60, text_h), Qt::AlignHCenter | Qt::AlignTop, QString::number(r));
  }
  painter.setPen(QColor(40, 40, 40));
  painter.setBrush(Qt::NoBrush);
  painter.drawRect(plot);
  painter.drawText(QRectF(plot.left(), plot.bottom() + text_h + 8, plot.width(), text_h), Qt::AlignHCenter | Qt::AlignTop,
                   QStringLiteral("expected rank (1 = best, %1 = worst)").arg(static_cast<int>(k)));
  painter.drawText(QRectF(plot.right() + 6, plot.top() - text_h - 2, value_w + 6, text_h), Qt::AlignLeft | Qt::AlignBottom,
                   QStringLiteral("R\u0304"));

  painter.setRenderHint(QPainter::Antialiasing, true);
  const double row_h = n > 0 ? plot.height() / static_cast<double>(n) : plot.height();
  for (size_t row = 0; row < n; ++row) {
    const size_t j = order[row];
    const double y = plot.top() + (static_cast<double>(row) + 0.5) * row_h;
    const double r = p.expected_ranks[j];
    painter.setPen(QColor(20, 20, 20));
    painter.drawText(QRectF(area.left() + 4, y - text_h / 2, label_w + 8, text_h), Qt::AlignRight | Qt::AlignVCenter,
                     p.methods[j]);
    painter.drawText(QRectF(plot.right() + 6, y - text_h / 2, value_w, text_h), Qt::AlignLeft | Qt::AlignVCenter,
                     number(r));
    if (!std::isfinite(r)) continue;
    const QColor colour(0, 114, 178);
    if (bars) {
      painter.setPen(QPen(colour, 2.5));
      painter.drawLine(QPointF(x_of(r - half), y), QPointF(x_of(r + half), y));
      painter.drawLine(QPointF(x_of(r - half), y - 6), QPointF(x_of(r - half), y + 6));
      painter.drawLine(QPointF(x_of(r + half), y - 6), QPointF(x_of(r + half), y + 6));
    }
    painter.setPen(QPen(QColor(20, 20, 20), 1));
    painter.setBrush(colour);
    painter.drawEllipse(QPointF(x_of(r), y), 5, 5);
    painter.setBrush(Qt::NoBrush);
  }
  painter.restore();
}

}  // namespace automode::views
