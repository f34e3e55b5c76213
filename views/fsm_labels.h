#pragma once
/// The texts the FSM editor shows for states, transitions and parameters, from the module registry.
#include <QString>
#include <string_view>

#include "core/fsm/pfsm.h"
#include "core/modules/module_registry.h"

namespace automode::views {

inline QString qstr(std::string_view s) { return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size())); }

/// "S<i>: <behaviour label>", e.g. "S0: Attraction"
QString state_label(const Pfsm& fsm, int state);

/// the attached parameters with the paper's symbols, e.g. "α=5" or "ξ=4 η=10.5"; empty when none
QString params_text(const ModuleSpec* module, const ModuleParams& params);

/// the condition label, e.g. "BlackFloor"
QString condition_label(int condition);

/// a value as the editor prints it: up to 6 significant digits, no trailing zeros
QString value_text(double value);

}  // namespace automode::views
