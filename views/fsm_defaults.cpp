#include "views/fsm_defaults.h"

#include <cmath>
#include <string>

namespace automode::views {

double default_parameter_value(const ModuleSpec& module, const ParameterSpec& param) {
  // Fig. 2 (modules-and-fsm.md §6.1): attraction α = 5, black/gray floor β = 1, fixed probability β = 0.25
  if (module.kind == ModuleKind::Behaviour && module.name == "attraction") return 5;
  if (module.kind == ModuleKind::Condition && param.flag == "p") {
    if (module.name == "fixed-probability") return 0.25;
    if (module.name == "black-floor" || module.name == "gray-floor" || module.name == "white-floor") return 1;
  }
  const double mid = (param.min + param.max) / 2;
  return param.type == ParamType::Integer ? std::floor(mid) : mid;
}

ModuleParams default_parameters(const ModuleSpec& module) {
  ModuleParams params;
  for (const ParameterSpec& p : module.params) params.set(std::string(p.flag), default_parameter_value(module, p));
  return params;
}

ModuleParams default_behaviour_parameters(int behaviour) {
  const ModuleSpec* m = find_behaviour(behaviour);
  return m ? default_parameters(*m) : ModuleParams{};
}

ModuleParams default_condition_parameters(int condition) {
  const ModuleSpec* m = find_condition(condition);
  return m ? default_parameters(*m) : ModuleParams{};
}

int default_condition() {
  if (const ModuleSpec* m = find_condition_by_name("black-floor")) return m->id;
  return conditions().front().id;
}

}  // namespace automode::views
