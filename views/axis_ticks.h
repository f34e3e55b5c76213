#pragma once
/// "Nice" axis ticks (1, 2, 5 × 10^k steps) and the tick label format, shared by the plots.
#include <QString>
#include <vector>

namespace automode::views {

struct AxisTicks {
  double lo = 0, hi = 1;      ///< the axis range, widened to whole steps
  double step = 0.2;
  std::vector<double> values;  ///< lo, lo + step, …, hi
};

/// About `target` ticks covering [lo, hi]; a degenerate or non-finite range becomes a unit range.
AxisTicks nice_ticks(double lo, double hi, int target = 5);
/// A tick label with as many decimals as the step needs ("0", "0.5", "0.05", "1e+06").
QString tick_label(double value, double step);

}  // namespace automode::views
