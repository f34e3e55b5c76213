#pragma once
/// Writes a Pfsm as an FSM string (modules-and-fsm.md §5.3 canonical form, §5.4 named dialect).
#include <string>

#include "core/fsm/pfsm.h"

namespace automode {

/// Canonical numeric string (skip-self targets, params rwm/att/rep and p/w, shortest reals); a
/// target the string cannot express, such as a self-loop, comes out as an index read_fsm refuses.
std::string write_fsm(const Pfsm& fsm);

/// Paper (Fig. 2) dialect with names and absolute targets, for display only.
std::string write_fsm_named(const Pfsm& fsm);

}  // namespace automode
