#pragma once
/// The values a module's parameters take when the editor creates or changes a behaviour or condition.
#include "core/fsm/pfsm.h"
#include "core/modules/module_registry.h"

namespace automode::views {

/// Default of one parameter: the paper's Fig. 2 values where the figure shows the parameter
/// (att = 5 for attraction, β = 1 for the floor conditions, β = 0.25 for fixed-probability),
/// otherwise the middle of the design-space range, rounded down to an integer for integer
/// parameters (rwm = 50, rep = 3, ξ = 5, η = 10).
double default_parameter_value(const ModuleSpec& module, const ParameterSpec& param);

/// Every parameter of module at its default, in the registry's order.
ModuleParams default_parameters(const ModuleSpec& module);

/// Defaults of behaviour / condition id; empty for an unknown id.
ModuleParams default_behaviour_parameters(int behaviour);
ModuleParams default_condition_parameters(int condition);

/// The condition of a transition drawn on the canvas: black-floor (Fig. 2's first edge), else the first one.
int default_condition();

}  // namespace automode::views
