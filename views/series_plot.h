#pragma once
/// The objective over time (x = time in s, y = F), painted with QPainter so the CLI renders it
/// offscreen; ObjectivePlot shows the live series of a run in a widget.
#include <QColor>
#include <QPainter>
#include <QPointF>
#include <QString>
#include <QWidget>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace automode::views {

struct SeriesPlotOptions {
  QString title;
  QString x_label = QStringLiteral("time (s)");
  QString y_label = QStringLiteral("F");
  QColor colour = QColor(0, 114, 178);
  double duration_s = 0;               ///< x axis [0, duration]; 0: up to the last point
  std::optional<double> y_min, y_max;  ///< default: the data's range, including 0
  std::optional<double> cursor_s;      ///< a vertical line at this time; its point is the one marked
  std::optional<double> cursor_value;  ///< F at the cursor, marked there (default: the last point before it)
};

/// One polyline of (t, F) points in `area`, with axes, ticks and tick labels; the last point (or,
/// with a cursor, the cursor's value or the last point at or before it) is marked and its value printed.
void paint_series_plot(QPainter& painter, const QRectF& area, std::span<const QPointF> points,
                       const SeriesPlotOptions& options = {});

class ObjectivePlot : public QWidget {
  Q_OBJECT

 public:
  explicit ObjectivePlot(QWidget* parent = nullptr);
  void clear();
  /// adds (t, value); a t earlier than the last point's starts a new series
  void append(double t, double value);
  void setSeries(std::vector<QPointF> series);
  const std::vector<QPointF>& series() const { return series_; }
  /// the x axis spans [0, seconds] (0: up to the last point)
  void setDuration(double seconds);
  void setOptions(SeriesPlotOptions options);
  const SeriesPlotOptions& options() const { return options_; }
  /// the tick shown in the arena, as a vertical line (nullopt: none), with its F marked (NaN: from the series)
  void setCursorTime(std::optional<double> seconds, double value = std::numeric_limits<double>::quiet_NaN());
  std::optional<double> cursorTime() const { return options_.cursor_s; }
  std::optional<double> cursorValue() const { return options_.cursor_value; }

  QSize sizeHint() const override { return {320, 180}; }
  QSize minimumSizeHint() const override { return {120, 80}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<QPointF> series_;
  SeriesPlotOptions options_;
};

}  // namespace automode::views
