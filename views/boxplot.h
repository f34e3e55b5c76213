#pragma once
/// Notched box-and-whisker plots with R's conventions (protocol-and-analysis.md §5.3), painted with
/// QPainter so the CLI renders them offscreen; ScoreBoxplot shows them in a widget.
#include <QColor>
#include <QPainter>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <optional>
#include <vector>

#include "views/box_stats.h"
#include "views/plot_frame.h"

namespace automode::views {

/// wide = robots / pseudo-reality, narrow = simulation (§5.3)
enum class BoxWidth { Wide, Narrow };

struct BoxSeries {
  QString label;  ///< consecutive series with the same label form one group, drawn side by side
  BoxStats stats;
  BoxWidth width = BoxWidth::Wide;
  QColor colour = QColor(0, 114, 178);
  int failures = 0;  ///< major failures left out of the stats: "X" marks at the top edge
  std::vector<double> points;  ///< when not empty, drawn as dots jittered across the box (the raw scores)
};

/// A series from raw values.
BoxSeries box_series(QString label, std::vector<double> values, BoxWidth width = BoxWidth::Wide,
                     QColor colour = QColor(0, 114, 178));

struct BoxplotOptions {
  bool notches = true;
  QString title;
  QString y_label = QStringLiteral("F");
  std::optional<double> y_min, y_max;  ///< default: the data's range (whiskers and outliers; never a notch)
  bool lower_is_better = false;        ///< a minimised task: the y label says so
};

/// A notch drawn within the data: R's median ± 1.58·IQR/√n cut to the whiskers' extent. R draws the
/// full notch (and warns "some notches went outside hinges"); for a handful of runs it reaches far
/// beyond any score (below 0 for a score that cannot be), a shape that would read as data, so the
/// painters clip it and say so under the plot.
struct DrawnNotch {
  double low = 0, high = 0;
  bool clipped = false;         ///< an end was cut to a whisker
  bool beyond_hinges = false;   ///< an end (after clipping) lies outside the box, as R allows
};
DrawnNotch drawn_notch(const BoxStats& stats);

/// What paint_boxplots laid out: the frame (value ↔ pixel) and the notes printed under the plot.
struct BoxplotLayout {
  PlotFrame frame;
  QStringList notes;
  QString y_label;  ///< as drawn, e.g. "F (lower is better)"
};

/// Boxes side by side in `area` (axes, tick labels, group labels below, notes under them). Empty
/// series draw axes only.
BoxplotLayout paint_boxplots(QPainter& painter, const QRectF& area, const std::vector<BoxSeries>& series,
                             const BoxplotOptions& options = {});

/// The scores of a run set as one box (or any series).
class ScoreBoxplot : public QWidget {
  Q_OBJECT

 public:
  explicit ScoreBoxplot(QWidget* parent = nullptr);
  /// one wide box of `scores`, labelled with the label set by setLabel
  void setScores(std::vector<double> scores);
  void setSeries(std::vector<BoxSeries> series);
  const std::vector<BoxSeries>& series() const { return series_; }
  void setLabel(QString label);
  void setOptions(BoxplotOptions options);
  const BoxplotOptions& options() const { return options_; }
  /// the notes under the last painted plot (e.g. notches clipped)
  QStringList notes() const { return notes_; }

  QSize sizeHint() const override { return {260, 220}; }
  QSize minimumSizeHint() const override { return {120, 100}; }

 protected:
  void paintEvent(QPaintEvent* event) override;

 private:
  std::vector<BoxSeries> series_;
  BoxplotOptions options_;
  QString label_ = QStringLiteral("scores");
  QStringList notes_;
};

}  // namespace automode::views
