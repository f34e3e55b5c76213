#pragma once
/// Box-plot statistics exactly as R's boxplot.stats (coef 1.5, protocol-and-analysis.md §5.3):
/// fivenum hinges, whiskers at the most extreme data within 1.5·IQR of the hinges, outliers beyond,
/// notches median ± 1.58·IQR/√n. Qt-free, so the study analysis and the CLI use them; views/ paints them.
#include <vector>

namespace automode {

struct BoxStats {
  double lower_whisker = 0, lower_hinge = 0, median = 0, upper_hinge = 0, upper_whisker = 0;
  double notch_low = 0, notch_high = 0;
  std::vector<double> outliers;  ///< in the input's order, as R returns them
  int n = 0;                     ///< values used (NaNs are dropped, as R's NAs; ±inf count)
};

/// R's fivenum: minimum, lower hinge, median, upper hinge, maximum of the sorted finite-or-infinite
/// values (NaN for an empty input).
std::vector<double> fivenum(std::vector<double> values);

/// R's boxplot.stats(values); n = 0 gives NaN statistics and no outliers.
BoxStats box_stats(std::vector<double> values);

}  // namespace automode
