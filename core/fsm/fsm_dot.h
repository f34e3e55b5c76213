#pragma once
/// Graphviz rendering of a Pfsm, byte for byte as AutoMoDe's GetReadableFormat (modules-and-fsm.md §7).
#include <string>

#include "core/fsm/pfsm.h"

namespace automode {

/// The DOT text of fsm (without AutoMoDe's GraphvizOnline address prefix).
std::string fsm_to_dot(const Pfsm& fsm);

}  // namespace automode
