#include "app/seed_test_result.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <QObject>
#include <QStringList>

#include "core/fsm/fsm_reader.h"
#include "core/modules/module_registry.h"

namespace automode::studio {

std::vector<double> SeedTestResult::valid_scores() const {
  std::vector<double> out;
  for (double s : scores)
    if (!std::isnan(s)) out.push_back(s);
  return out;
}

QString design_label(const QString& name, const QString& design, int max_chars) {
  if (!name.trimmed().isEmpty()) return name.trimmed();
  const QString text = design.simplified();
  if (text.startsWith(QStringLiteral("weights:"))) return QObject::tr("EvoStick network");
  if (text.isEmpty()) return QObject::tr("(no design)");
  // an FSM is told by its states' behaviours ("attraction, stop"), a string by its start
  QString label = text;
  if (auto fsm = read_fsm(text.toStdString())) {
    QStringList states;
    for (const PfsmState& s : fsm->fsm.states) {
      const ModuleSpec* b = find_behaviour(s.behaviour);
      states << (b ? QString::fromUtf8(b->name.data(), static_cast<qsizetype>(b->name.size())) : QStringLiteral("?"));
    }
    label = states.join(QStringLiteral(", "));
  }
  return label.size() <= max_chars ? label : label.left(std::max(1, max_chars - 1)).trimmed() + QStringLiteral("\u2026");
}

QString seeds_label(const SeedTestResult& r) {
  if (r.seeds.empty()) return QObject::tr("no seeds");
  const quint64 first = r.seeds.front(), last = r.seeds.back();
  QString s = r.seeds.size() == 1 ? QObject::tr("seed %1").arg(first) : QObject::tr("seeds %1\u2013%2").arg(first).arg(last);
  if (r.cancelled) s += QObject::tr(" (cancelled after %1)").arg(r.seeds.size());
  return s;
}

double mean_of(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  return std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
}

double median_of(std::vector<double> values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(values.begin(), values.end());
  const size_t n = values.size();
  return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2;
}

}  // namespace automode::studio
