#include "app/duration_format.h"

#include <cmath>

namespace automode::studio {

QString format_hms(double seconds) {
  if (!std::isfinite(seconds)) return QStringLiteral("--:--:--");
  const bool negative = seconds < 0;
  const long long s = static_cast<long long>(std::floor(std::fabs(seconds)));
  return QStringLiteral("%1%2:%3:%4")
      .arg(negative ? QStringLiteral("−") : QString())
      .arg(s / 3600, 2, 10, QChar('0'))
      .arg(s / 60 % 60, 2, 10, QChar('0'))
      .arg(s % 60, 2, 10, QChar('0'));
}

}  // namespace automode::studio
