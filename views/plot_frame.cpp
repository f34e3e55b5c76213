#include "views/plot_frame.h"

#include <QFontMetricsF>
#include <algorithm>

namespace automode::views {

PlotFrame::PlotFrame(const QPainter& painter, const QRectF& area, AxisTicks y, QString title, QString y_label,
                     int bottom_rows, double top_reserve_px)
    : area_(area), y_(std::move(y)), title_(std::move(title)), y_label_(std::move(y_label)), top_reserve_(top_reserve_px) {
  const QFontMetricsF fm(painter.font());
  text_h_ = fm.height();
  double label_w = 0;
  for (double v : y_.values) label_w = std::max(label_w, fm.horizontalAdvance(tick_label(v, y_.step)));
  const double left = label_w + 10 + (y_label_.isEmpty() ? 0 : text_h_ + 4);
  const double top = title_.isEmpty() ? text_h_ / 2 + 4 : text_h_ + 10;
  const double bottom = bottom_rows * text_h_ + 10;
  plot_ = area.adjusted(left, top, -12, -bottom);
  if (plot_.width() < 10) plot_.setWidth(10);
  if (plot_.height() < 10) plot_.setHeight(10);
}

double PlotFrame::yToPixel(double v) const {
  const double span = y_.hi - y_.lo;
  const double pad = 0.04 * plot_.height();
  const double h = std::max(plot_.height() - 2 * pad - top_reserve_, 1.0);
  return plot_.bottom() - pad - (span > 0 ? (v - y_.lo) / span : 0.5) * h;
}

void PlotFrame::paint(QPainter& p) const {
  p.save();
  p.fillRect(area_, Qt::white);
  p.setRenderHint(QPainter::Antialiasing, false);
  for (double v : y_.values) {
    const double py = yToPixel(v);
    p.setPen(QColor(232, 232, 232));
    p.drawLine(QPointF(plot_.left(), py), QPointF(plot_.right(), py));
    p.setPen(QColor(40, 40, 40));
    p.drawLine(QPointF(plot_.left() - 4, py), QPointF(plot_.left(), py));
    p.drawText(QRectF(area_.left(), py - text_h_ / 2, plot_.left() - 6 - area_.left(), text_h_),
               Qt::AlignRight | Qt::AlignVCenter, tick_label(v, y_.step));
  }
  p.setPen(QColor(40, 40, 40));
  p.setBrush(Qt::NoBrush);
  p.drawRect(plot_);
  if (!title_.isEmpty())
    p.drawText(QRectF(plot_.left(), area_.top() + 2, plot_.width(), text_h_ + 4), Qt::AlignCenter, title_);
  if (!y_label_.isEmpty()) {
    p.translate(area_.left() + 2, plot_.center().y());
    p.rotate(-90);
    p.drawText(QRectF(-plot_.height() / 2, 0, plot_.height(), text_h_), Qt::AlignCenter, y_label_);
  }
  p.restore();
}

}  // namespace automode::views
