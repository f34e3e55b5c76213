#pragma once
/// The expected-rank plot of the paper's Figs. 5 and 7 (protocol-and-analysis.md §5.2): one row per
/// method ordered by R̄ (best on top), a point at R̄ and a bar R̄ ± CD̄/2, so two bars that do not
/// overlap mark a significant difference; the rank axis runs from 1 (best) to k; T, p and CD̄ printed.
#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>
#include <vector>

#include "experiments/analysis/study_analysis.h"

namespace automode::views {

struct ExpectedRankPlot {
  QString title;
  std::vector<QString> methods;        ///< any order; the plot sorts by expected rank
  std::vector<double> expected_ranks;  ///< R̄_j
  double cd_expected_rank = 0;         ///< CD̄; no bars when not finite
  int k = 0, b = 0;
  double statistic = 0, p_value = 1;  ///< NaN statistic: printed as undefined
  double alpha = 0.05;
};

/// The plot of one environment's analysis (`title` defaults to the environment's name).
ExpectedRankPlot expected_rank_plot(const RankAnalysis& analysis, double alpha, QString title = {});

/// A size that gives every row room: width 640, height grows with k.
QSize expected_rank_plot_size(const ExpectedRankPlot& plot);

/// "T = 5.643, df = 2, p = 0.0595, CD̄ = 0.863 (b = 8, k = 3, α = 0.05)"
QString expected_rank_caption(const ExpectedRankPlot& plot);

/// Paints the plot into `area` (white background included).
void paint_expected_ranks(QPainter& painter, const QRectF& area, const ExpectedRankPlot& plot);

}  // namespace automode::views
