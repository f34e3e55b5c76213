#pragma once
/// The per-task panels of a study (protocol-and-analysis.md §5.3): per method a wide box for the
/// robots' stand-in (pseudo-reality or tracking logs) and a narrow box for simulation to its right,
/// on the task's own F (no inversion); major failures as X marks, counted in the legend; a notch
/// that reaches beyond the whiskers is cut at them and named under the plot (views/boxplot.h).
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <string>
#include <vector>

#include "experiments/analysis/study_analysis.h"
#include "views/boxplot.h"

namespace automode::views {

/// the colour of the j-th method (colour-blind safe palette, cycling)
QColor method_colour(size_t j);

/// The boxes of `task`: grouped by method in study order, non-simulation environments first (wide).
std::vector<BoxSeries> task_box_series(const StudyAnalysis& analysis, const std::string& task);

/// "wide: pseudo-reality · narrow: simulation" for the environments that have runs on `task`.
QString task_box_legend(const StudyAnalysis& analysis, const std::string& task);

/// width grows with the number of boxes
QSize task_boxplot_size(const StudyAnalysis& analysis, const std::string& task);

/// true when the runs of `task` say it is minimised (cost = F rather than −F)
bool task_minimised(const StudyAnalysis& analysis, const std::string& task);

/// One panel: title = task and legend, y axis F ("lower is better" for a minimised task); notches
/// cut at the whiskers as paint_boxplots does.
BoxplotLayout paint_task_boxplots(QPainter& painter, const QRectF& area, const StudyAnalysis& analysis, const std::string& task);

}  // namespace automode::views
