#pragma once
/// The study the screenshot tour runs for the Protocol dock's picture (a fresh clone has no finished
/// study to show): the reduced Study B at the smallest budgets that still race (Chocolate's minimum
/// 900, Vanilla 300 runs), its recorded C-Human designs, 5 runs per environment — 6 150 runs, about
/// a minute on two idle cores.
#include <QString>

namespace automode::studio {

/// Writes DIR/study-b-tour.json from `resources` (the repository's resources/ directory); its
/// path, or empty with `error` set.
QString write_tour_study(const QString& dir, const QString& resources, QString* error);

}  // namespace automode::studio
