#pragma once
// FSMs shared by the FSM editor tests.
#include <string>

#include "core/fsm/pfsm.h"

namespace automode::views::test {

// the paper's Fig. 2 (modules-and-fsm.md §6.1), canonical
inline const std::string kFig2Canonical =
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1";

// the same in the named dialect, absolute targets
inline const std::string kFig2Named =
    "--nstates 2 --s0 attraction --alpha0 5 --n0 1 --n0x0 1 --c0x0 black-floor --beta0x0 1 --s1 stop --n1 2 "
    "--n1x0 0 --c1x0 fixed-probability --beta1x0 0.25 --n1x1 0 --c1x1 gray-floor --beta1x1 1";

// Fig. 2 from its decoded table
inline Pfsm fig2() {
  return Pfsm{{PfsmState{4, ModuleParams{{{"att", 5}}}, {PfsmEdge{1, 0, ModuleParams{{{"p", 1}}}}}},
               PfsmState{1, {}, {PfsmEdge{0, 5, ModuleParams{{{"p", 0.25}}}}, PfsmEdge{0, 1, ModuleParams{{{"p", 1}}}}}}}};
}

}  // namespace automode::views::test
