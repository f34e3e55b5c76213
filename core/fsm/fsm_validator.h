#pragma once
/// Checks a Pfsm against the grammar and the design space of modules-and-fsm.md §5.3 and §8.
#include <string>
#include <vector>

#include "core/fsm/pfsm.h"
#include "core/modules/module_registry.h"

namespace automode {

/// One finding: an error (not a design of the space) or a warning; the message names the place,
/// and state / edge say it for a program (-1: the FSM as a whole / the state itself).
struct FsmIssue {
  bool error;
  std::string message;
  int state = -1;
  int edge = -1;
};

/// Every problem of fsm: counts, targets, self-loops, module ids, missing, out-of-space and irrelevant params.
std::vector<FsmIssue> validate_fsm(const Pfsm& fsm, int max_states = kMaxStates, int max_edges = kMaxEdges);

/// validate_fsm's findings and, as warnings, what is legal but probably not meant: states no
/// transition path from the initial state reaches (they never run), and an FSM without states
/// (which has no initial state). For a designer's problems list: all of them at once.
std::vector<FsmIssue> fsm_problems(const Pfsm& fsm, int max_states = kMaxStates, int max_edges = kMaxEdges);

/// True when value lies in the design space of spec; integer parameters must also be integral.
bool in_design_space(const ParameterSpec& spec, double value);

/// The design-space domain of spec as text, e.g. "integer 1..100" or "real [0, 1]".
std::string describe_domain(const ParameterSpec& spec);

}  // namespace automode
