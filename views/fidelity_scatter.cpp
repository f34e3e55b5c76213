#include "views/fidelity_scatter.h"

#include <QFontMetricsF>
#include <QPolygonF>
#include <algorithm>
#include <cmath>

#include "views/plot_frame.h"

namespace automode::views {

namespace {
const QColor kWithin(0, 114, 178), kOutside(213, 94, 0), kInk(40, 40, 40);

QString percent(double share) { return QString::number(std::lround(100 * share)) + QStringLiteral(" %"); }

QString title_of(const FidelityAnalysis& a, const std::string& task) {
  for (const FidelityTask& t : a.tasks) {
    if (t.task != task) continue;
    const QString rho = std::isfinite(t.spearman) ? QString::number(t.spearman, 'f', 2) : QStringLiteral("n/a");
    return QString::fromStdString(task) + QStringLiteral(" \u2014 %1 pairs, Spearman %2, within \u00b1%3: %4")
                                              .arg(t.pairs)
                                              .arg(rho, percent(a.tolerance), percent(t.share_within));
  }
  return QString::fromStdString(task);
}
}  // namespace

FidelityScatterLayout paint_fidelity_scatter(QPainter& p, const QRectF& area, const FidelityAnalysis& a,
                                             const std::string& task, const FidelityScatterOptions& o) {
  std::vector<const FidelityPair*> pairs;
  double lo = INFINITY, hi = -INFINITY;
  for (const FidelityPair& pair : a.pairs) {
    if (pair.task != task) continue;
    pairs.push_back(&pair);
    for (double v : {pair.here_median, pair.reference_median})
      if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;
  // scores are mostly ≥ 0: start the axes at 0 so the band's wedge shows its origin
  if (lo > 0 && lo < 0.5 * hi) lo = 0;
  FidelityScatterLayout layout;
  layout.axis = nice_ticks(lo, hi, 5);
  const AxisTicks& ax = layout.axis;

  p.save();
  p.setRenderHint(QPainter::Antialiasing, true);
  const QFontMetricsF fm(p.font());
  const QString suffix = o.lower_is_better ? QObject::tr(" (lower is better)") : QString();
  const PlotFrame frame(p, area, ax, title_of(a, task), QObject::tr("median here") + suffix, 2, fm.height() + 6);
  frame.paint(p);
  const QRectF plot = frame.plot();
  layout.plot = plot;
  // x as the frame's y: the same range and the same 4 % padding, so the identity is the diagonal
  const double pad = 0.04 * plot.width();
  auto px = [&](double x) { return plot.left() + pad + (x - ax.lo) / (ax.hi - ax.lo) * (plot.width() - 2 * pad); };
  auto at = [&](double x, double y) { return QPointF(px(x), frame.yToPixel(y)); };
  p.setPen(kInk);
  for (double v : ax.values) {
    const double x = px(v);
    p.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 4));
    const QString label = tick_label(v, ax.step);
    const double w = fm.horizontalAdvance(label) + 2;
    p.drawText(QRectF(std::clamp(x - w / 2, area.left(), area.right() - w), plot.bottom() + 5, w, fm.height()),
               Qt::AlignHCenter | Qt::AlignTop, label);
  }
  p.drawText(QRectF(plot.left(), plot.bottom() + 5 + fm.height(), plot.width(), fm.height()), Qt::AlignCenter,
             QObject::tr("median in %1").arg(o.reference_label) + suffix);

  p.setClipRect(plot.adjusted(-1, -1, 1, 1));
  p.setPen(QPen(QColor(110, 110, 110), 1.2));
  layout.identity_from = at(ax.lo, ax.lo);
  layout.identity_to = at(ax.hi, ax.hi);
  p.drawLine(layout.identity_from, layout.identity_to);
  // the band y = x ± tol·|x|, bent at 0 when the range holds it
  for (double sign : {1.0, -1.0}) {
    QPolygonF band;
    for (double x : {ax.lo, 0.0, ax.hi})
      if (x >= ax.lo && x <= ax.hi) band << at(x, x + sign * a.tolerance * std::fabs(x));
    p.setPen(QPen(QColor(150, 150, 150), 1, Qt::DashLine));
    p.drawPolyline(band);
  }
  for (const FidelityPair* pair : pairs) {
    const QPointF q = at(pair->reference_median, pair->here_median);
    layout.points.push_back(q);
    const QColor c = pair->within ? kWithin : kOutside;
    p.setPen(QPen(c.darker(130), 1));
    p.setBrush(c);
    p.drawEllipse(q, 3.5, 3.5);
    if (!pair->within) {
      p.setPen(kInk);
      p.drawText(q + QPointF(5, -4), QString::fromStdString(pair->id));
    }
  }
  p.setClipping(false);
  // the legend, in the strip the frame keeps free at the top of the plot
  double lx = plot.left() + 6;
  const double ly = plot.top() + 4, mid = ly + fm.height() / 2;
  auto entry = [&](const QColor& c, const QString& text) {
    p.setPen(QPen(c.darker(130), 1));
    p.setBrush(c);
    p.drawEllipse(QPointF(lx + 3, mid), 3.5, 3.5);
    p.setPen(kInk);
    p.drawText(QPointF(lx + 10, ly + fm.ascent()), text);
    lx += 10 + fm.horizontalAdvance(text) + 14;
  };
  entry(kWithin, QObject::tr("within \u00b1%1").arg(percent(a.tolerance)));
  entry(kOutside, QObject::tr("outside (labelled)"));
  auto line_entry = [&](const QPen& pen, const QString& text) {
    p.setPen(pen);
    p.drawLine(QPointF(lx, mid), QPointF(lx + 16, mid));
    p.setPen(kInk);
    p.drawText(QPointF(lx + 20, ly + fm.ascent()), text);
    lx += 20 + fm.horizontalAdvance(text) + 14;
  };
  line_entry(QPen(QColor(110, 110, 110), 1.2), QObject::tr("identity"));
  line_entry(QPen(QColor(150, 150, 150), 1, Qt::DashLine), QObject::tr("band"));
  p.restore();
  return layout;
}

}  // namespace automode::views
