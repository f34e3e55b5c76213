#pragma once
/// The frame shared by the plots: margins sized to the tick labels, a white plot area with a y
/// grid, y tick labels, a rotated y label and a title.
#include <QPainter>
#include <QRectF>
#include <QString>

#include "views/axis_ticks.h"

namespace automode::views {

class PlotFrame {
 public:
  /// lays out `area` for the y ticks and `bottom_rows` text rows under the plot (x labels);
  /// `top_reserve_px` keeps a strip at the top of the plot free of data (for marks)
  PlotFrame(const QPainter& painter, const QRectF& area, AxisTicks y, QString title, QString y_label, int bottom_rows,
            double top_reserve_px = 0);

  QRectF plot() const { return plot_; }
  const AxisTicks& y() const { return y_; }
  /// the ticks' range spans the plot less 4% at each end (R's axis extension) and the top reserve
  double yToPixel(double v) const;
  /// the y axis only; the caller draws the x axis
  void paint(QPainter& painter) const;

 private:
  QRectF area_, plot_;
  AxisTicks y_;
  QString title_, y_label_;
  double text_h_ = 12;
  double top_reserve_ = 0;
};

}  // namespace automode::views
