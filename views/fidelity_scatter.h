#pragma once
/// The scatter plot of `automode fidelity` (issue 13): per (task, FSM) pair the median here against
/// the reference's median, on one range for both axes, with the identity line and the tolerance
/// band (|here − ref| ≤ tolerance·|ref|); pairs outside the band in a second colour, labelled.
#include <QPainter>
#include <QPointF>
#include <QRectF>
#include <QSize>
#include <QString>
#include <string>
#include <vector>

#include "experiments/analysis/fidelity_analysis.h"
#include "views/axis_ticks.h"

namespace automode::views {

struct FidelityScatterOptions {
  QString reference_label = QStringLiteral("reference");  ///< names the x axis: "median in <label>"
  bool lower_is_better = false;                            ///< said on the axes (SPC)
};

/// Where the painter put things, for tests and callers that annotate.
struct FidelityScatterLayout {
  QRectF plot;
  AxisTicks axis;               ///< the same ticks on x and y
  std::vector<QPointF> points;  ///< pixel positions of the task's pairs, in the analysis' order
  QPointF identity_from, identity_to;  ///< the identity line's ends, (lo, lo) and (hi, hi)
};

/// Paints the pairs of `task`; the title carries the task, its pair count, Spearman and the share within.
FidelityScatterLayout paint_fidelity_scatter(QPainter& painter, const QRectF& area, const FidelityAnalysis& analysis,
                                             const std::string& task, const FidelityScatterOptions& options = {});

inline QSize fidelity_scatter_size() { return {560, 540}; }

}  // namespace automode::views
