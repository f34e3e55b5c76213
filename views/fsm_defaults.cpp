#include "views/fsm_defaults.h"

#include <string>

namespace automode::views {

double default_parameter_value(const ModuleSpec&, const ParameterSpec& param) { return param.editor_default; }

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
