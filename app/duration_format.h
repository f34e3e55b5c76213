#pragma once
/// Durations as the panels show them: countdowns and ETAs.
#include <QString>

namespace automode::studio {

/// "hh:mm:ss" (hours may exceed 99), truncated to whole seconds; negative values get a minus sign.
QString format_hms(double seconds);

}  // namespace automode::studio
