#include "views/fsm_labels.h"

#include <QStringList>

#include <string>

namespace automode::views {

QString state_label(const Pfsm& fsm, int state) {
  const ModuleSpec* b = find_behaviour(fsm.states[state].behaviour);
  return QString("S%1: %2").arg(state).arg(b ? qstr(b->label) : QString("behaviour %1").arg(fsm.states[state].behaviour));
}

QString value_text(double value) { return QString::number(value, 'g', 6); }

QString params_text(const ModuleSpec* module, const ModuleParams& params) {
  QStringList parts;
  for (const auto& [key, value] : params.values) {
    const ParameterSpec* spec = module ? module->param(key) : nullptr;
    parts << QString("%1=%2").arg(spec ? qstr(spec->symbol) : QString::fromStdString(key), value_text(value));
  }
  return parts.join(' ');
}

QString condition_label(int condition) {
  const ModuleSpec* c = find_condition(condition);
  return c ? qstr(c->label) : QString("condition %1").arg(condition);
}

}  // namespace automode::views
