#pragma once
/// R's boxplot.stats for the painters: the Qt-free code lives in core/statistics/box_stats.h (the
/// study analysis needs it without Qt); these names keep the views' spelling.
#include "core/statistics/box_stats.h"

namespace automode::views {

using automode::box_stats;
using automode::BoxStats;
using automode::fivenum;

}  // namespace automode::views
