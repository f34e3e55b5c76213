#pragma once
/// Deployment of a PFSM with AutoMoDe (`automode_main --fsm-config`, the `fsm-config` attribute of
/// `automode_controller`): the limits of modules-and-fsm.md §5.3/§8 and the canonical string of §5.
#include <string>

#include "core/fsm/pfsm.h"
#include "core/util/expected.h"

namespace automode {

/// The canonical FSM string (write_fsm) of a PFSM that AutoMoDe can run as designed: at most
/// kMaxStates states and kMaxEdges edges per state, AutoMoDe module ids, every parameter present and
/// inside the design space, no self-loop. Otherwise an error listing every violation.
Expected<std::string> automode_fsm_string(const Pfsm& fsm);

}  // namespace automode
