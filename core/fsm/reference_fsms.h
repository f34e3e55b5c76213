#pragma once
/// FSMs every client needs by name: the paper's Fig. 2 example and the engine's benchmark F4.
#include <string>

namespace automode {

/// The paper's Fig. 2 FSM in the canonical dialect (modules-and-fsm.md §6.1).
inline const std::string kFig2Fsm =
    "--nstates 2 --s0 4 --att0 5 --n0 1 --n0x0 0 --c0x0 0 --p0x0 1 --s1 1 --n1 2 --n1x0 0 --c1x0 5 --p1x0 0.25 "
    "--n1x1 0 --c1x1 1 --p1x1 1";

/// F4, the 4-state benchmark FSM of the engine's acceptance figures.
inline const std::string kF4Fsm =
    "--nstates 4 --s0 0 --rwm0 20 --n0 2 --n0x0 0 --c0x0 0 --p0x0 0.9 --n0x1 1 --c0x1 3 --p0x1 3 --w0x1 2.5 --s1 1 "
    "--n1 1 --n1x0 0 --c1x0 5 --p1x0 0.02 --s2 4 --att2 3 --n2 1 --n2x0 2 --c2x0 4 --p2x0 2 --w2x0 5 --s3 3 --n3 2 "
    "--n3x0 1 --c3x0 0 --p3x0 1 --n3x1 0 --c3x1 2 --p3x1 0.5";

}  // namespace automode
