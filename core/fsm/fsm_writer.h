#pragma once
/// Writes a Pfsm as an FSM string (modules-and-fsm.md §5.3 canonical form, §5.4 named dialect).
#include <string>

#include "core/fsm/pfsm.h"

namespace automode {

/// Canonical numeric string: skip-self targets, behaviour params rwm/att/rep, edge params p/w,
/// reals in their shortest round-trip form; the Pfsm must pass validate_fsm without errors.
std::string write_fsm(const Pfsm& fsm);

/// Paper (Fig. 2) dialect with names and absolute targets, for display only.
std::string write_fsm_named(const Pfsm& fsm);

}  // namespace automode
